// The shaders in JavaScript and TypeScript, found on tree-sitter's syntax tree.
#pragma once

#include <cstddef>
#include <string_view>

#include "sources/host_file.h"
#include "sources/literal.h"

namespace shadecheck::sources {

// Finds the shaders in host[begin, end), parsed as `kind` (JavaScript, TypeScript or TSX): the
// whole of a .js file, or one inline <script> of an HTML file. Positions are the host's.
void extract_from_script(std::string_view host, std::size_t begin, std::size_t end, HostKind kind,
                         const HostLines& lines, Extraction& out);

}  // namespace shadecheck::sources
