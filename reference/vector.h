// GLSL's vec2, vec3, vec4 and mat4 over any of the reference's number types (double, float, Half,
// BoundedValue). glm cannot be instantiated on Half or BoundedValue, and the lighting code must be
// one text for every precision model, so the few operations the chapter's shaders use live here.
//
// Evaluation order follows the GLSL source left to right, e.g. dot(a, b) = (a.x*b.x + a.y*b.y)
// + a.z*b.z and mat4 * vec4 = ((c0*v.x + c1*v.y) + c2*v.z) + c3*v.w, column-major like GLSL. The
// tolerance does not depend on this order: BoundedValue overloads dot and the matrix product with
// a bound that holds for every summation order.
#pragma once

#include <glm/glm.hpp>

#include "reference/precision.h"

namespace shadecheck::reference {

template <class T>
struct Vec2 {
  T x{}, y{};  // a texture coordinate's s and t
};

template <class T>
struct Vec3 {
  T x{}, y{}, z{};
  friend Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  // Component-wise, as GLSL's vec3 * vec3 (light colour times base colour).
  friend Vec3 operator*(const Vec3& a, const Vec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
  friend Vec3 operator*(const Vec3& a, const T& s) { return {a.x * s, a.y * s, a.z * s}; }
};

template <class T>
struct Vec4 {
  T x{}, y{}, z{}, w{};
  Vec3<T> xyz() const { return {x, y, z}; }
};

// Column-major, like GLSL and glm: columns[c] is column c.
template <class T>
struct Mat4 {
  Vec4<T> columns[4];
};

template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return (a.x * b.x + a.y * b.y) + a.z * b.z;
}

template <class T>
Vec4<T> operator*(const Mat4<T>& m, const Vec4<T>& v) {
  auto row = [&](auto pick) {
    return ((pick(m.columns[0]) * v.x + pick(m.columns[1]) * v.y) + pick(m.columns[2]) * v.z) +
           pick(m.columns[3]) * v.w;
  };
  return {row([](const Vec4<T>& c) { return c.x; }), row([](const Vec4<T>& c) { return c.y; }),
          row([](const Vec4<T>& c) { return c.z; }), row([](const Vec4<T>& c) { return c.w; })};
}

// GLSL normalize(x) = x * inversesqrt(dot(x, x)); normalize(vec3(0)) is NaN, as on both drivers.
template <class T>
Vec3<T> normalize(const Vec3<T>& v) {
  return v * inversesqrt(dot(v, v));
}

// The robust normalize the extremes study recommends (docs/extremes.md): scaled by the largest
// component first, so that dot() neither overflows (|v| near 1e30) nor underflows (|v| near
// 1e-40), and vec3(0) for a zero vector instead of NaN. The GLSL it mirrors, operation for
// operation (shaders/extremes/robust/):
//   float m = max(abs(v.x), max(abs(v.y), abs(v.z)));
//   if (m <= 0.0) return vec3(0.0);
//   vec3 s = v / m;
//   return s * inversesqrt(dot(s, s));
template <class T>
Vec3<T> robust_normalize(const Vec3<T>& v) {
  const T m = gl_max(gl_abs(v.x), gl_max(gl_abs(v.y), gl_abs(v.z)));
  if (m <= T(0.0)) return {T(0.0), T(0.0), T(0.0)};
  const Vec3<T> s{v.x / m, v.y / m, v.z / m};
  return s * inversesqrt(dot(s, s));
}

// Entering a stage: host values (double) or attributes (float) converted to the model's type.
template <class T>
Vec3<T> to_vec3(const glm::dvec3& v) {
  return {to<T>(v.x), to<T>(v.y), to<T>(v.z)};
}
template <class T>
Vec4<T> to_vec4(const glm::dvec4& v) {
  return {to<T>(v.x), to<T>(v.y), to<T>(v.z), to<T>(v.w)};
}
template <class T>
Mat4<T> to_mat4(const glm::dmat4& m) {
  Mat4<T> r;
  for (int c = 0; c < 4; ++c) r.columns[c] = to_vec4<T>(m[c]);
  return r;
}
template <class T>
glm::dvec3 to_dvec3(const Vec3<T>& v) {
  return {as_double(v.x), as_double(v.y), as_double(v.z)};
}
template <class T>
glm::dvec4 to_dvec4(const Vec4<T>& v) {
  return {as_double(v.x), as_double(v.y), as_double(v.z), as_double(v.w)};
}

}  // namespace shadecheck::reference
