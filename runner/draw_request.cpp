#include "runner/draw_request.h"

#include <glm/gtc/type_ptr.hpp>

namespace shadecheck::runner {

namespace {

template <typename T>
UniformValue make(UniformValue::Type type, const T& value) {
  const float* first = glm::value_ptr(value);  // column-major for matrices, as GL expects
  UniformValue out;
  out.type = type;
  out.values.assign(first, first + sizeof(T) / sizeof(float));
  return out;
}

}  // namespace

UniformValue UniformValue::of(float v) {
  UniformValue out;
  out.values = {v};
  return out;
}
UniformValue UniformValue::of(const glm::vec2& v) { return make(Type::Vec2, v); }
UniformValue UniformValue::of(const glm::vec3& v) { return make(Type::Vec3, v); }
UniformValue UniformValue::of(const glm::vec4& v) { return make(Type::Vec4, v); }
UniformValue UniformValue::of(const glm::mat2& m) { return make(Type::Mat2, m); }
UniformValue UniformValue::of(const glm::mat3& m) { return make(Type::Mat3, m); }
UniformValue UniformValue::of(const glm::mat4& m) { return make(Type::Mat4, m); }

UniformValue UniformValue::of_ints(Type type, std::vector<std::int32_t> values) {
  UniformValue value;
  value.type = type;
  value.ints = std::move(values);
  return value;
}

int component_count(UniformValue::Type type) {
  using T = UniformValue::Type;
  switch (type) {
    case T::Float:
    case T::Int:
    case T::Bool:
    case T::Sampler2D:
    case T::SamplerCube:
      return 1;
    case T::Vec2:
    case T::IVec2:
    case T::BVec2:
      return 2;
    case T::Vec3:
    case T::IVec3:
    case T::BVec3:
      return 3;
    case T::Vec4:
    case T::IVec4:
    case T::BVec4:
    case T::Mat2:
      return 4;
    case T::Mat3:
      return 9;
    case T::Mat4:
      return 16;
  }
  return 1;
}

bool is_integer_type(UniformValue::Type type) {
  using T = UniformValue::Type;
  switch (type) {
    case T::Int:
    case T::IVec2:
    case T::IVec3:
    case T::IVec4:
    case T::Bool:
    case T::BVec2:
    case T::BVec3:
    case T::BVec4:
    case T::Sampler2D:
    case T::SamplerCube:
      return true;
    default:
      return false;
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
    case T::Int:
      return "int";
    case T::IVec2:
      return "ivec2";
    case T::IVec3:
      return "ivec3";
    case T::IVec4:
      return "ivec4";
    case T::Bool:
      return "bool";
    case T::BVec2:
      return "bvec2";
    case T::BVec3:
      return "bvec3";
    case T::BVec4:
      return "bvec4";
    case T::Sampler2D:
      return "sampler2D";
    case T::SamplerCube:
      return "samplerCube";
  }
  return "?";
}

std::optional<UniformValue::Type> uniform_type_named(std::string_view glsl) {
  for (int t = 0; t <= static_cast<int>(UniformValue::Type::SamplerCube); ++t) {
    const auto type = static_cast<UniformValue::Type>(t);
    if (glsl == type_name(type)) return type;
  }
  return std::nullopt;
}

std::array<float, 4> FrameResult::pixel(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)) *
                        4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

const CapturedVarying* FrameResult::varying(const std::string& name) const {
  for (const CapturedVarying& v : varyings)
    if (v.name == name) return &v;
  return nullptr;
}

}  // namespace shadecheck::runner
