// The chapter's two program shapes as vertex-stage and fragment-stage functions over any number
// type. evaluate.cpp runs them in double, float and Half; tolerance.cpp runs them in
// BoundedValue. Keeping one text for both is what makes the tolerance the bound of the very
// computation the reference performs.
#pragma once

#include "reference/evaluate.h"
#include "reference/lighting.h"
#include "reference/texture.h"

namespace shadecheck::reference::detail {

// Everything the vertex stage's uniforms hold, in the stage's type. `upload` turns a host double
// into the stage's type (with whatever rounding or error the model attaches to an upload).
template <class T>
struct Program {
  bool per_fragment = false;
  Mat4<T> model;
  bool has_normal_matrix = false;
  Mat4<T> normal_matrix;
  Lighting<T> lighting;
  bool normalize_interpolated_normal = true;  // Listing 8.5 line 34
  bool robust_normalize = false;              // the extremes study's robust variants
  // The base colour's texture, read per fragment at the interpolated texture coordinate; null
  // where the base colour is not a texture.
  const scene::Texture* texture = nullptr;
};

template <class T, class Upload>
Lighting<T> lighting_uniforms(const scene::Scene& scene, const HostMatrices& host,
                              Upload&& upload) {
  auto v3 = [&](const glm::dvec3& v) { return Vec3<T>{upload(v.x), upload(v.y), upload(v.z)}; };
  Lighting<T> out;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const scene::Light& light = scene.lights[i];
    LightUniforms<T>& u = out.lights.emplace_back();
    u.kind = light.kind;
    u.color = v3(light.color);
    u.direction = v3(host.light_directions.at(i));
    u.position = v3(light.position);
    u.attenuated = light.attenuation.has_value();
    if (u.attenuated) u.attenuation = v3(*light.attenuation);
    u.inner_cos = upload(scene::cosine_of_degrees(light.inner_degrees));
    u.outer_cos = upload(scene::cosine_of_degrees(light.outer_degrees));
    u.smooth_edge = light.smooth_edge;
  }
  SurfaceTerms<T>& t = out.terms;
  t.clamp_cosine = scene.model.clamp_cosine;
  t.robust_normalize = scene.model.robust_normalize;
  t.has_ambient = scene.ambient.has_value();
  if (t.has_ambient) t.ambient = v3(*scene.ambient);
  t.specular = scene.model.specular;
  t.specular_gated = scene.model.specular_gated;
  t.specular_color = v3(scene.material.specular_color);
  t.shininess = upload(scene.material.shininess);
  t.eye = v3(scene.camera.eye);
  t.has_emissive = scene.material.emissive.has_value();
  if (t.has_emissive) t.emissive = v3(*scene.material.emissive);
  t.attenuation_twice = scene.model.attenuation_twice;
  return out;
}

template <class T, class Upload>
Program<T> program(const scene::Scene& scene, const HostMatrices& host, Upload&& upload) {
  auto m4 = [&](const glm::dmat4& m) {
    Mat4<T> r;
    for (int c = 0; c < 4; ++c)
      r.columns[c] = {upload(m[c].x), upload(m[c].y), upload(m[c].z), upload(m[c].w)};
    return r;
  };
  Program<T> p;
  p.per_fragment = scene.model.evaluation == scene::Evaluation::PerFragment;
  p.model = m4(host.model);
  p.has_normal_matrix = scene.model.uses_normal_matrix;
  if (p.has_normal_matrix)
    p.normal_matrix = m4(normal_matrix_in_form(host.model, scene.model.normal_matrix_form));
  p.lighting = lighting_uniforms<T>(scene, host, upload);
  p.normalize_interpolated_normal = scene.model.normalize_interpolated_normal;
  p.robust_normalize = scene.model.robust_normalize;
  if (scene.base_color_source == scene::BaseColorSource::Texture && scene.texture &&
      scene.texture->image)
    p.texture = &*scene.texture;
  return p;
}

template <class T>
struct Varyings {
  Vec4<T> color;           // v_Color
  Vec3<T> world_position;  // v_Position
  Vec3<T> normal;          // v_Normal
  Vec2<T> tex_coord;       // v_TexCoord of textured programs
};

// The vertex shader minus gl_Position (which is always fp32, see evaluate.h).
template <class T>
Varyings<T> vertex_stage(const Program<T>& p, const Vec4<T>& a_position, const Vec4<T>& a_normal,
                         const Vec4<T>& a_color, const Vec2<T>& a_tex_coord = {}) {
  Varyings<T> out;
  out.tex_coord = a_tex_coord;
  out.normal =
      vertex_normal(a_normal, p.has_normal_matrix ? &p.normal_matrix : nullptr, p.robust_normalize);
  out.world_position = world_position(p.model, a_position);
  out.color =
      p.per_fragment ? a_color : surface_color(p.lighting, out.normal, out.world_position, a_color);
  return out;
}

// The fragment shader: Listing 8.5's per-fragment lighting, or the pass-through of Listing 8.1.
template <class T>
Vec4<T> fragment_stage(const Program<T>& p, const Varyings<T>& in) {
  if (!p.per_fragment) return in.color;
  const Vec3<T> normal =
      p.normalize_interpolated_normal ? normalize_as(in.normal, p.robust_normalize) : in.normal;
  if constexpr (SamplesTextures<T>) {
    if (p.texture != nullptr)
      return surface_color(p.lighting, normal, in.world_position,
                           texture_sample(*p.texture, in.tex_coord));
  }
  return surface_color(p.lighting, normal, in.world_position, in.color);
}

// The vertex's texture coordinate as the host uploads it (a float pair), or (0, 0) where the
// mesh has none.
inline glm::dvec2 tex_coord_of(const scene::Mesh& mesh, std::size_t vertex) {
  return vertex < mesh.tex_coords.size() ? glm::dvec2(mesh.tex_coords[vertex]) : glm::dvec2(0.0);
}

// The vertex's attributes as the host uploads them (floats), the base colour taken from the mesh
// or, for programs that set it in the shader, from the scene.
inline glm::dvec4 base_color_of(const scene::Scene& scene, const scene::Mesh& mesh,
                                std::size_t vertex) {
  if (scene.base_color_source == scene::BaseColorSource::Attribute && vertex < mesh.colors.size())
    return glm::dvec4(mesh.colors[vertex]);
  return scene.base_color;
}

}  // namespace shadecheck::reference::detail
