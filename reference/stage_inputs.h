// What enters a stage in each precision model: uploaded uniforms, attributes, and varyings
// interpolated as Mesa interpolates them. Shared by evaluate() and FrameReference, so that both
// compute the very same values.
#pragma once

#include <array>
#include <type_traits>

#include <glm/glm.hpp>

#include "reference/precision.h"
#include "reference/vector.h"

namespace shadecheck::reference::detail {

// A host double as the stage sees it: Exact keeps it; otherwise glUniform* stores a float,
// which the stage then reads in its own type (fp16 for mediump on llvmpipe).
template <class T>
T upload(double x) {
  if constexpr (std::is_same_v<T, double>) {
    return x;
  } else {
    return to<T>(static_cast<double>(static_cast<float>(x)));
  }
}

template <class T>
Vec4<T> attribute(const glm::dvec4& v) {
  return {to<T>(v.x), to<T>(v.y), to<T>(v.z), to<T>(v.w)};
}
template <class T>
Vec2<T> attribute(const glm::dvec2& v) {
  return {to<T>(v.x), to<T>(v.y)};
}

// Varying interpolation: Mesa interpolates in fp32 whatever the fragment shader's precision; the
// fragment stage then reads the value in its own type. Exact interpolates in double.
// interpolated() is the sum in its order, for one fragment's weights B (float or double) or a
// batch's lanes of them, with the vertex values V in the same number type.
template <class B, class V>
[[gnu::always_inline]] inline B interpolated(const B& b0, const B& b1, const B& b2, V v0, V v1,
                                             V v2) {
  return (b0 * v0 + b1 * v1) + b2 * v2;
}

template <class TF, class TV>
TF interpolate(const std::array<double, 3>& b, const TV& v0, const TV& v1, const TV& v2) {
  using I = std::conditional_t<std::is_same_v<TF, double>, double, float>;
  const auto in_i = [](const auto& x) { return static_cast<I>(as_double(x)); };
  const I r = interpolated(static_cast<I>(b[0]), static_cast<I>(b[1]), static_cast<I>(b[2]),
                           in_i(v0), in_i(v1), in_i(v2));
  return to<TF>(static_cast<double>(r));
}

template <class TF, class TV>
Vec2<TF> interpolate(const std::array<double, 3>& b, const Vec2<TV>& a, const Vec2<TV>& c,
                     const Vec2<TV>& d) {
  return {interpolate<TF>(b, a.x, c.x, d.x), interpolate<TF>(b, a.y, c.y, d.y)};
}

template <class TF, class TV>
Vec3<TF> interpolate(const std::array<double, 3>& b, const Vec3<TV>& a, const Vec3<TV>& c,
                     const Vec3<TV>& d) {
  return {interpolate<TF>(b, a.x, c.x, d.x), interpolate<TF>(b, a.y, c.y, d.y),
          interpolate<TF>(b, a.z, c.z, d.z)};
}

template <class TF, class TV>
Vec4<TF> interpolate(const std::array<double, 3>& b, const Vec4<TV>& a, const Vec4<TV>& c,
                     const Vec4<TV>& d) {
  return {interpolate<TF>(b, a.x, c.x, d.x), interpolate<TF>(b, a.y, c.y, d.y),
          interpolate<TF>(b, a.z, c.z, d.z), interpolate<TF>(b, a.w, c.w, d.w)};
}

}  // namespace shadecheck::reference::detail
