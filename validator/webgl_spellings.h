// What WebGL 1 accepts but glslang's GLSL ES 1.00 front end refuses, spelled so that glslang
// takes it. Every change keeps each line's length, so that lines and columns stay put.
#pragma once

#include <string>
#include <vector>

#include "validator/tokens.h"

namespace shadecheck::validator {

// Rewrites `text` (the shader's source, `tokens` its tokenize()) for glslang:
// - a `//` comment that a backslash continues onto the next line is blanked, that line too: the
//   WebGL conformance suite takes the continued line as comment, glslang's ES 1.00 scanner as
//   code;
// - a for loop's `++i` or `--i` becomes `i++` or `i--`. GLSL ES 1.00 Appendix A section 4
//   lists only the postfix forms, but the effect is the same and WebGL takes the prefix ones
//   too (its conformance suite compiles loops written so); glslang refuses them.
void respell_for_glslang(const std::vector<Token>& tokens, std::string& text);

// Text glslang reads before the shader under WebGL 1. WebGL accepts a global initializer that
// is not a constant expression (a uniform, another global, a built-in function), which glslang
// refuses in GLSL ES 1.00 unless GL_EXT_shader_non_constant_global_initializers is enabled; the
// webgl-global-initializer rule then refuses what WebGL does not accept there.
const char* webgl1_preamble();

}  // namespace shadecheck::validator
