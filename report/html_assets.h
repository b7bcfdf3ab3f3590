// The offline page's sources (report/html/), embedded at build time by report/html/embed.cmake.
#pragma once

namespace shadecheck::html_assets {

extern const char* const k_page_html;  // the skeleton, with the places html_page() fills
extern const char* const k_page_css;
extern const char* const k_page_js;

}  // namespace shadecheck::html_assets
