// The chapter's lighting model (Equations 8.1 to 8.4) and the normal matrix, written once and
// templated on the number type so that the same text evaluates exactly (double), in fp32
// (float), in fp16 (Half) and with error bounds (BoundedValue).
//
// The reference never reads shader text: these functions are what the scene's LightingModel
// declares the program computes, in the order Listings 8.1 to 8.5 compute it.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "reference/vector.h"
#include "scene/scene.h"

namespace shadecheck::reference {

// One light's uniforms, in the stage's number type.
template <class T>
struct LightUniforms {
  scene::LightKind kind = scene::LightKind::Directional;
  Vec3<T> color;      // u_LightColor
  Vec3<T> direction;  // u_LightDirection: world space, towards the light, as the host uploads it
  Vec3<T> position;   // u_LightPosition: world space
  bool attenuated = false;
  Vec3<T> attenuation;  // (constant, linear, quadratic) of 1 / (c + l d + q d^2)
  // Spot: the cut-offs' cosines as the host uploads them, and the edge (direction is the axis).
  T inner_cos{}, outer_cos{};
  bool smooth_edge = true;
};

// What the model composes besides the lights: the switches of the equations and the uniforms of
// the terms the scene declares (ambient, specular, emissive).
template <class T>
struct SurfaceTerms {
  bool clamp_cosine = true;       // false only for models other than the chapter's (diagnosis)
  bool robust_normalize = false;  // the extremes study's robust normalize (vector.h) for L, V, H
  bool has_ambient = false;
  Vec3<T> ambient;  // u_AmbientLight
  scene::Specular specular = scene::Specular::None;
  bool specular_gated = true;
  Vec3<T> specular_color;
  T shininess{};
  Vec3<T> eye;  // the viewer, world space
  bool has_emissive = false;
  Vec3<T> emissive;
  bool attenuation_twice = false;  // true only for a model other than the scene's (diagnosis)
};

// The lights and the terms: everything surface_color() reads.
template <class T>
struct Lighting {
  std::vector<LightUniforms<T>> lights;
  SurfaceTerms<T> terms;
};

// The terms beyond the chapter's (specular, attenuation) take pow, sqrt and a division, which a
// number type must provide to evaluate them; reference/per_fragment_batch.inc's lanes do not, and
// FrameReference runs programs with those terms one fragment at a time.
template <class T>
concept CarriesEveryTerm = requires(const T& x) {
  gl_pow(x, x);
  gl_sqrt(x);
  x / x;
};

// normalize(v), or the robust normalize of the extremes study's variants (vector.h).
template <class T>
Vec3<T> normalize_as(const Vec3<T>& v, bool robust) {
  return robust ? robust_normalize(v) : normalize(v);
}

// Equation 8.1 with Equation 8.4's cos(theta) = dot(L, N):
//   <diffuse> = <light color> * <base color> * max(dot(L, N), 0)
// evaluated as Listing 8.1 line 18 writes it: (u_LightColor * a_Color.rgb) * nDotL.
template <class T>
Vec3<T> diffuse_reflection(const Vec3<T>& light_color, const Vec3<T>& base_rgb, const T& n_dot_l) {
  return light_color * base_rgb * n_dot_l;
}

// The clamp of Listing 8.1 line 16: a negative dot product means the light reaches the back
// face, which the chapter treats as no light (Figure 8.11).
template <class T>
T clamped_cosine(const Vec3<T>& light_direction, const Vec3<T>& unit_normal) {
  return gl_max(dot(light_direction, unit_normal), T(0.0));
}

// Equation 8.2: <ambient> = <ambient light color> * <base color>.
template <class T>
Vec3<T> ambient_reflection(const Vec3<T>& ambient_color, const Vec3<T>& base_rgb) {
  return ambient_color * base_rgb;
}

// L: constant for a directional light; normalize(u_LightPosition - position) for a point light
// (Listing 8.4 line 21, Listing 8.5 line 36).
template <class T>
Vec3<T> light_direction_at(const LightUniforms<T>& light, const Vec3<T>& world_position,
                           bool robust) {
  if (light.kind == scene::LightKind::Directional) return light.direction;
  return normalize_as(light.position - world_position, robust);
}

// GLSL's reflect(I, N) = I - 2.0 * dot(N, I) * N (GLSL ES 1.00 section 8.4).
template <class T>
Vec3<T> reflect(const Vec3<T>& i, const Vec3<T>& n) {
  return i - n * (T(2.0) * dot(n, i));
}

// value where test > 0, else 0: the gate of a term that exists only on the lit side.
template <class T>
T where_positive(const T& test, const T& value) {
  return test > T(0.0) ? value : T(0.0);
}

// The specular factor pow(max(cos, 0), shininess), with V = normalize(eye - position) and cos
// Phong's dot(reflect(-L, N), V) or Blinn-Phong's dot(N, normalize(L + V)).
template <CarriesEveryTerm T>
T specular_factor(const SurfaceTerms<T>& terms, const Vec3<T>& l, const Vec3<T>& n,
                  const Vec3<T>& world_position) {
  const Vec3<T> v = normalize_as(terms.eye - world_position, terms.robust_normalize);
  const T cosine = terms.specular == scene::Specular::BlinnPhong
                       ? dot(n, normalize_as(l + v, terms.robust_normalize))
                       : dot(reflect(Vec3<T>{-l.x, -l.y, -l.z}, n), v);
  return gl_pow(gl_max(cosine, T(0.0)), terms.shininess);
}

// A point light's attenuation 1 / (c + l * d + q * d * d), d = length(u_LightPosition - position).
template <CarriesEveryTerm T>
T attenuation_factor(const LightUniforms<T>& light, const Vec3<T>& world_position) {
  const Vec3<T> to_light = light.position - world_position;
  const T d = gl_sqrt(dot(to_light, to_light));
  const Vec3<T>& k = light.attenuation;
  return T(1.0) / ((k.x + k.y * d) + k.z * d * d);
}

// GLSL's smoothstep(e0, e1, x): t = clamp((x - e0) / (e1 - e0), 0.0, 1.0); t * t * (3.0 - 2.0 * t).
template <CarriesEveryTerm T>
T smoothstep(const T& e0, const T& e1, const T& x) {
  const T t = gl_clamp((x - e0) / (e1 - e0), T(0.0), T(1.0));
  return t * t * (T(3.0) - T(2.0) * t);
}

// A spot light's cone: the cosine between its axis and the direction from the light to the
// point, dot(-L, axis), through smoothstep(cos(outer), cos(inner), .) or, with a hard edge, 1
// above cos(outer) and 0 below.
template <CarriesEveryTerm T>
T spot_factor(const LightUniforms<T>& light, const Vec3<T>& l) {
  const T cosine = dot(Vec3<T>{-l.x, -l.y, -l.z}, light.direction);
  if (!light.smooth_edge) return where_positive(cosine - light.outer_cos, T(1.0));
  return smoothstep(light.outer_cos, light.inner_cos, cosine);
}

// One light's part of the colour: diffuse, then the specular term where the scene has one (on
// the lit side only, unless it says otherwise), the sum attenuated by distance where the light is,
// and confined to its cone for a spot light.
template <class T>
Vec3<T> light_contribution(const LightUniforms<T>& light, const SurfaceTerms<T>& terms,
                           const Vec3<T>& n, const Vec3<T>& world_position, const Vec3<T>& rgb) {
  const Vec3<T> l = light_direction_at(light, world_position, terms.robust_normalize);
  const T n_dot_l = terms.clamp_cosine ? clamped_cosine(l, n) : dot(l, n);
  Vec3<T> color = diffuse_reflection(light.color, rgb, n_dot_l);
  if constexpr (CarriesEveryTerm<T>) {
    if (terms.specular != scene::Specular::None) {
      T factor = specular_factor(terms, l, n, world_position);
      // The unclamped cosine: the clamped one is 0 on the whole unlit side, where its error
      // would leave every gate open.
      if (terms.specular_gated) factor = where_positive(dot(l, n), factor);
      color = color + light.color * terms.specular_color * factor;
    }
    if (light.attenuated) {
      const T attenuation = attenuation_factor(light, world_position);
      color = color * attenuation;
      if (terms.attenuation_twice) color = color * attenuation;
    }
    if (light.kind == scene::LightKind::Spot) color = color * spot_factor(light, l);
  }
  return color;
}

// Equation 8.3 for every light: the lights' parts in order, then ambient and emissive where the
// scene has them, with the base colour's alpha, as Listing 8.2 line 23 assembles v_Color.
template <class T>
Vec4<T> surface_color(const Lighting<T>& lighting, const Vec3<T>& unit_normal,
                      const Vec3<T>& world_position, const Vec4<T>& base) {
  const Vec3<T> rgb = base.xyz();
  const SurfaceTerms<T>& terms = lighting.terms;
  Vec3<T> color =
      light_contribution(lighting.lights.front(), terms, unit_normal, world_position, rgb);
  for (std::size_t i = 1; i < lighting.lights.size(); ++i)
    color = color + light_contribution(lighting.lights[i], terms, unit_normal, world_position, rgb);
  if (terms.has_ambient) color = color + ambient_reflection(terms.ambient, rgb);
  if (terms.has_emissive) color = color + terms.emissive;
  return {color.x, color.y, color.z, base.w};
}

// The vertex stage's normal: normalize(vec3(u_NormalMatrix * a_Normal)) when the model uses the
// normal matrix (Listing 8.3 line 16), normalize(vec3(a_Normal)) otherwise (Listing 8.1 line 14).
// a_Normal is a vec4 fed three components, so its w is 1 (GL's default attribute w); the
// inverse transpose of an affine model matrix has a zero translation column, so w adds nothing.
template <class T>
Vec3<T> vertex_normal(const Vec4<T>& a_normal, const Mat4<T>* normal_matrix, bool robust = false) {
  if (normal_matrix == nullptr) return normalize_as(a_normal.xyz(), robust);
  return normalize_as(((*normal_matrix) * a_normal).xyz(), robust);
}

// vec3(u_ModelMatrix * a_Position): the world position a point light needs (Listing 8.4 line 19).
template <class T>
Vec3<T> world_position(const Mat4<T>& model, const Vec4<T>& a_position) {
  return (model * a_position).xyz();
}

// The normal matrix: the inverse transpose of the model matrix ("the magic matrix"), computed as
// the chapter's host does (Matrix4.setInverseOf, then transpose).
glm::dmat4 normal_matrix(const glm::dmat4& model);

// The cofactor matrix of the model matrix: det(M) times the inverse transpose. It transforms
// normals to the same directions (they are normalised afterwards; for det < 0 it also flips
// them, which callers must undo if they want the inverse transpose's orientation) and, having no
// division, stays finite and usable where the inverse transpose breaks down near singular M.
glm::dmat4 cofactor_normal_matrix(const glm::dmat4& model);

// The cofactor matrix as a host should upload it in place of the inverse transpose: multiplied
// by the sign of det(M), so that normals keep the inverse transpose's orientation under a mirror,
// and divided by its largest upper-left 3x3 entry, so that its entries stay near 1 in fp32
// whatever the model's scale (normals are normalised afterwards; any positive factor is free).
// Finite for every finite M, singular ones included (scene::NormalMatrixForm::Cofactor).
glm::dmat4 scaled_cofactor_normal_matrix(const glm::dmat4& model);

// The normal matrix in the form the scene's host computes it.
glm::dmat4 normal_matrix_in_form(const glm::dmat4& model, scene::NormalMatrixForm form);

}  // namespace shadecheck::reference
