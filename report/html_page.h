// index.html, the report folder's page for a browser: one file that works offline, opened from
// disk, its CSS and JavaScript inline and its figures embedded as JSON (docs/report.md).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadecheck {

// What ran, for the page's context section.
struct PageContext {
  std::string command_line;  // as the shell would take it back
  std::string version;       // "shadecheck 0.1.0"
};

// The page: `data` is what page.js draws ({"kind": "check" | "tradeoff" | "extremes", ...}),
// inside a <script type="application/json"> that no text in it can close.
std::string html_page(std::string_view title, const nlohmann::json& data,
                      const PageContext& context);

// Text for inside an HTML element or a quoted attribute: & < > " escaped.
std::string escape_html(std::string_view text);

// RFC 4648 base64, for the pixel planes a per-run script hands to the page.
std::string base64(const unsigned char* bytes, std::size_t size);

// The float32 values for page.js: their bytes grouped by significance (every value's lowest
// byte first), zlib-compressed, as base64; empty if zlib fails. The page inflates them with the
// browser's DecompressionStream and reads them back as a Float32Array.
std::string float_plane(const std::vector<float>& values);

}  // namespace shadecheck
