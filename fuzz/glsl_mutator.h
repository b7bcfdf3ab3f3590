// A structure-aware mutator for GLSL ES source. Byte-level mutation of a shader mostly breaks
// its syntax, so glslang stops in its parser and the type checker, the WebGL rules and the
// lighting lints behind it are rarely reached. These mutations work on tokens and statements
// instead and keep most shaders well formed: they swap a type, an operator, a qualifier or an
// identifier for another of its kind, move or copy whole statements, and insert statements and
// preprocessor lines made from a small grammar of the language.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace shadecheck::fuzz {

// One mutation of `source`, chosen by `seed`, at most `max_size` bytes long. The same source
// and seed give the same result. When no mutation applies (no tokens), the source comes back
// unchanged.
std::string mutate_glsl(std::string_view source, std::uint32_t seed, std::size_t max_size);

}  // namespace shadecheck::fuzz
