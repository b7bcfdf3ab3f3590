#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "validator/tokens.h"

namespace shadecheck::validator {

// What a shader is checked against.
//  webgl1: GLSL ES 1.00 with Appendix A enforced and the WebGL 1.0 spec's own restrictions.
//  gles2:  GLSL ES 1.00 as an OpenGL ES 2.0 driver may accept it (Appendix A is a minimum there).
//  gl:     desktop GLSL, for shaders already ported.
//  webgl2: GLSL ES 3.00 with the WebGL 2.0 spec's own restrictions.
//  gles3:  GLSL ES 3.00 as an OpenGL ES 3.0 driver accepts it, at the ES 3.0 minimum limits.
enum class Target { WebGL1, GLES2, GL, WebGL2, GLES3 };

std::optional<Target> target_from_name(std::string_view name);
std::string_view to_string(Target target);

bool is_webgl(Target target);  // webgl1, webgl2
bool is_es3(Target target);    // webgl2, gles3

// The target of the same family for the other GLSL ES version: webgl1 <-> webgl2,
// gles2 <-> gles3; gl stays gl.
Target for_es_version(Target target, bool es3);

// The version the first #version directive names: 300 for "#version 300 es", the number for
// any other, 100 where there is none (GLSL ES 3.00 section 3.4: no directive means 1.00).
int declared_version(const std::vector<Token>& tokens);

}  // namespace shadecheck::validator
