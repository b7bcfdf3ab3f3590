// Binding a request's attributes and uniforms to a linked program, strictly: a mismatch
// between what the host supplies and what the program uses is exactly the kind of bug
// (a renamed u_LightColor, a forgotten a_Normal) that silently renders something plausible.
#include <optional>
#include <set>

#include "runner/gl/gl_backend.h"

namespace shadecheck::runner::gl {

namespace {

std::optional<UniformValue::Type> uniform_type(GLenum type) {
  using T = UniformValue::Type;
  switch (type) {
    // glUniform*f may set bool uniforms too (GLSL ES 1.00 and GL both allow it).
    case GL_FLOAT:
    case GL_BOOL:
      return T::Float;
    case GL_FLOAT_VEC2:
    case GL_BOOL_VEC2:
      return T::Vec2;
    case GL_FLOAT_VEC3:
    case GL_BOOL_VEC3:
      return T::Vec3;
    case GL_FLOAT_VEC4:
    case GL_BOOL_VEC4:
      return T::Vec4;
    case GL_FLOAT_MAT2:
      return T::Mat2;
    case GL_FLOAT_MAT3:
      return T::Mat3;
    case GL_FLOAT_MAT4:
      return T::Mat4;
    default:
      return std::nullopt;  // ints, samplers: not supplied by this harness
  }
}

const char* type_name(UniformValue::Type type) {
  using T = UniformValue::Type;
  switch (type) {
    case T::Float:
      return "float";
    case T::Vec2:
      return "vec2";
    case T::Vec3:
      return "vec3";
    case T::Vec4:
      return "vec4";
    case T::Mat2:
      return "mat2";
    case T::Mat3:
      return "mat3";
    case T::Mat4:
      return "mat4";
  }
  return "?";
}

void set_uniform(const Api& api, GLint location, const UniformValue& value) {
  using T = UniformValue::Type;
  const GLsizei count = static_cast<GLsizei>(value.values.size()) / component_count(value.type);
  const float* v = value.values.data();
  switch (value.type) {
    case T::Float:
      api.Uniform1fv(location, count, v);
      break;
    case T::Vec2:
      api.Uniform2fv(location, count, v);
      break;
    case T::Vec3:
      api.Uniform3fv(location, count, v);
      break;
    case T::Vec4:
      api.Uniform4fv(location, count, v);
      break;
    case T::Mat2:
      api.UniformMatrix2fv(location, count, GL_FALSE, v);
      break;
    case T::Mat3:
      api.UniformMatrix3fv(location, count, GL_FALSE, v);
      break;
    case T::Mat4:
      api.UniformMatrix4fv(location, count, GL_FALSE, v);
      break;
  }
}

void unused(const std::string& kind, const std::string& name, Diagnostics& diagnostics) {
  diagnostics.warning("", 0, 0, "backend-unused-input",
                      kind + " '" + name + "' is supplied but not active in the linked program");
}

void missing(const std::string& kind, const std::string& name, Diagnostics& diagnostics) {
  diagnostics.error(
      "", 0, 0, "backend-missing-input",
      kind + " '" + name + "' is active in the linked program but no binding supplies it");
}

}  // namespace

bool bind_inputs(const Api& api, GLuint program, const DrawRequest& request,
                 std::vector<BoundAttribute>& attributes, Diagnostics& diagnostics) {
  bool ok = true;
  std::set<std::string> active_names;
  for (const ActiveInput& input : active_attributes(api, program)) {
    active_names.insert(input.name);
    const auto it = request.attributes.find(input.name);
    if (it == request.attributes.end()) {
      missing("attribute", input.name, diagnostics);
      ok = false;
    } else if (input.type != GL_FLOAT && input.type != GL_FLOAT_VEC2 &&
               input.type != GL_FLOAT_VEC3 && input.type != GL_FLOAT_VEC4) {
      diagnostics.error(
          "", 0, 0, "backend-input-type",
          "attribute '" + input.name + "' is a matrix; only float..vec4 attributes are fed");
      ok = false;
    } else if (input.location >= 0) {
      attributes.push_back({static_cast<GLuint>(input.location), it->second});
    }
  }
  for (const auto& [name, stream] : request.attributes)
    if (!active_names.contains(name)) unused("attribute", name, diagnostics);

  active_names.clear();
  api.UseProgram(program);
  for (const ActiveInput& input : active_uniforms(api, program)) {
    active_names.insert(input.name);
    auto it = request.uniforms.find(input.name);
    if (it == request.uniforms.end()) it = request.uniforms.find(input.name + "[0]");
    if (it == request.uniforms.end()) {
      missing("uniform", input.name, diagnostics);
      ok = false;
      continue;
    }
    const UniformValue& value = it->second;
    const auto expected = uniform_type(input.type);
    const auto per_element = static_cast<std::size_t>(component_count(value.type));
    if (!expected || *expected != value.type) {
      diagnostics.error("", 0, 0, "backend-input-type",
                        "uniform '" + input.name + "' is supplied as " + type_name(value.type) +
                            (expected ? std::string(" but declared ") + type_name(*expected)
                                      : std::string(" but its type is not a float type")));
      ok = false;
    } else if (value.values.empty() || value.values.size() % per_element != 0 ||
               value.values.size() > per_element * static_cast<std::size_t>(input.size)) {
      diagnostics.error("", 0, 0, "backend-input-type",
                        "uniform '" + input.name + "' is given " +
                            std::to_string(value.values.size()) + " floats; it takes whole " +
                            type_name(value.type) + "s, at most " + std::to_string(input.size));
      ok = false;
    } else {
      set_uniform(api, input.location, value);
    }
  }
  for (const auto& [name, value] : request.uniforms) {
    std::string base = name;
    if (base.ends_with("[0]")) base.resize(base.size() - 3);
    if (!active_names.contains(base)) unused("uniform", name, diagnostics);
  }
  return check(api, diagnostics, "setting uniforms") && ok;
}

}  // namespace shadecheck::runner::gl
