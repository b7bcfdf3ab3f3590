// The chapter's lighting model (Equations 8.1 to 8.4) and the normal matrix, written once and
// templated on the number type so that the same text evaluates exactly (double), in fp32
// (float), in fp16 (Half) and with error bounds (BoundedValue).
//
// The reference never reads shader text: these functions are what the scene's LightingModel
// declares the program computes, in the order Listings 8.1 to 8.5 compute it.
#pragma once

#include <glm/glm.hpp>

#include "reference/vector.h"
#include "scene/scene.h"

namespace shadecheck::reference {

// The uniforms of the chapter's programs, in the stage's number type.
template <class T>
struct LightUniforms {
  scene::LightKind kind = scene::LightKind::Directional;
  Vec3<T> color;      // u_LightColor
  Vec3<T> direction;  // u_LightDirection: world space, towards the light, as the host uploads it
  Vec3<T> position;   // u_LightPosition: world space
  bool clamp_cosine = true;  // false only for models other than the chapter's (diagnosis)
  bool has_ambient = false;
  Vec3<T> ambient;                // u_AmbientLight
  bool robust_normalize = false;  // the extremes study's robust normalize (vector.h) for L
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
Vec3<T> light_direction_at(const LightUniforms<T>& light, const Vec3<T>& world_position) {
  if (light.kind == scene::LightKind::Directional) return light.direction;
  return normalize_as(light.position - world_position, light.robust_normalize);
}

// Equation 8.3: diffuse + ambient (ambient only when the scene has an ambient light), with the
// base colour's alpha, as Listing 8.2 line 23 assembles v_Color.
template <class T>
Vec4<T> surface_color(const LightUniforms<T>& light, const Vec3<T>& unit_normal,
                      const Vec3<T>& world_position, const Vec4<T>& base) {
  const Vec3<T> rgb = base.xyz();
  const Vec3<T> l = light_direction_at(light, world_position);
  const T n_dot_l = light.clamp_cosine ? clamped_cosine(l, unit_normal) : dot(l, unit_normal);
  Vec3<T> color = diffuse_reflection(light.color, rgb, n_dot_l);
  if (light.has_ambient) color = color + ambient_reflection(light.ambient, rgb);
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
