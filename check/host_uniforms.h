// The uniforms a program has beyond the lighting model's, set from the scene's [uniforms] table
// as written (docs/scene-format.md): the model does not evaluate them, so a scene sets them to
// the values under which the program computes what the model declares.
#pragma once

#include <optional>
#include <string>

#include "runner/draw_request.h"
#include "scene/scene.h"

namespace shadecheck::check {

// The literal as a uniform of `type` ("float", "vec3", "ivec2", "bool", "mat3", "float[4]")
// takes it: whole elements, at most the array's length (GL sets an array from its first
// element), numbers for float types, integers for int types, booleans for bool types. Or why not.
std::optional<runner::UniformValue> written_uniform(const scene::UniformLiteral& literal,
                                                    const std::string& type, std::string& why_not);

}  // namespace shadecheck::check
