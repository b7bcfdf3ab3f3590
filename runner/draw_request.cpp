#include "runner/draw_request.h"

#include <glm/gtc/type_ptr.hpp>

namespace shadecheck::runner {

namespace {

template <typename T>
UniformValue make(UniformValue::Type type, const T& value) {
  const float* first = glm::value_ptr(value);  // column-major for matrices, as GL expects
  return UniformValue{type, std::vector<float>(first, first + sizeof(T) / sizeof(float))};
}

}  // namespace

UniformValue UniformValue::of(float v) { return UniformValue{Type::Float, {v}}; }
UniformValue UniformValue::of(const glm::vec2& v) { return make(Type::Vec2, v); }
UniformValue UniformValue::of(const glm::vec3& v) { return make(Type::Vec3, v); }
UniformValue UniformValue::of(const glm::vec4& v) { return make(Type::Vec4, v); }
UniformValue UniformValue::of(const glm::mat2& m) { return make(Type::Mat2, m); }
UniformValue UniformValue::of(const glm::mat3& m) { return make(Type::Mat3, m); }
UniformValue UniformValue::of(const glm::mat4& m) { return make(Type::Mat4, m); }

int component_count(UniformValue::Type type) {
  switch (type) {
    case UniformValue::Type::Float:
      return 1;
    case UniformValue::Type::Vec2:
      return 2;
    case UniformValue::Type::Vec3:
      return 3;
    case UniformValue::Type::Vec4:
      return 4;
    case UniformValue::Type::Mat2:
      return 4;
    case UniformValue::Type::Mat3:
      return 9;
    case UniformValue::Type::Mat4:
      return 16;
  }
  return 1;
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
