// The shaders in an HTML page, found on gumbo's HTML5 parse: <script type="x-shader/...">
// elements, and the shaders in its inline JavaScript.
#pragma once

#include <string_view>

#include "sources/host_file.h"
#include "sources/literal.h"

namespace shadecheck::sources {

void extract_from_html(std::string_view host, const HostLines& lines, Extraction& out);

}  // namespace shadecheck::sources
