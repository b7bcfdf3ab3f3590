#include "extremes/host_change.h"

#include <fmt/format.h>

#include "check/compare.h"
#include "scene/scene_reader.h"
#include "validator/reflect.h"

namespace shadecheck::extremes {

namespace {

// The fragment stage's float precision, as check/conformance.cpp reads it: what its float-typed
// interface variables carry (the default precision statement gives every undecorated one the same).
std::string fragment_precision(const validator::ShaderInterface& fragment) {
  for (const auto& v : fragment.variables) {
    if (v.type.find("vec") == std::string::npos && v.type.find("float") == std::string::npos &&
        v.type.find("mat") == std::string::npos)
      continue;
    if (v.precision == "mediump" || v.precision == "lowp") return v.precision;
  }
  return "highp";
}

}  // namespace

scene::Scene camera_relative(scene::Scene s) {
  const glm::dvec3 eye = s.camera.eye;
  scene::Transform shift;
  shift.kind = scene::Transform::Kind::Translate;
  shift.vector = -eye;
  // Matrix4's steps multiply on the right, so a first step acts last: M' = T(-eye) * M.
  s.model_transforms.insert(s.model_transforms.begin(), shift);
  s.camera.center -= eye;
  s.camera.eye = glm::dvec3(0.0);
  if (s.light.kind == scene::LightKind::Point) s.light.position -= eye;
  return s;
}

scene::Scene with_cofactor_normal_matrix(scene::Scene s) {
  s.model.normal_matrix_form = scene::NormalMatrixForm::Cofactor;
  return s;
}

scene::Scene with_host_change(scene::Scene s, HostChange change) {
  switch (change) {
    case HostChange::None: return s;
    case HostChange::CameraRelative: return camera_relative(std::move(s));
    case HostChange::CofactorNormalMatrix: return with_cofactor_normal_matrix(std::move(s));
    case HostChange::UnitNormals: s.mesh.normalize_normals = true; return s;
  }
  return s;
}

std::optional<PreparedProgram> prepare_program(const std::filesystem::path& scene_file, HostChange change,
                                               Diagnostics& diags) {
  auto scene = scene::read_scene(scene_file, diags);
  if (!scene) return std::nullopt;
  *scene = with_host_change(std::move(*scene), change);
  auto vs = validator::load_source(scene->vertex_shader.string(), validator::Stage::Vertex, diags);
  auto fs = validator::load_source(scene->fragment_shader.string(), validator::Stage::Fragment, diags);
  if (!vs || !fs) return std::nullopt;
  auto vs_iface = validator::reflect_shader(*vs, diags);
  auto fs_iface = validator::reflect_shader(*fs, diags);
  if (!vs_iface || !fs_iface) return std::nullopt;
  auto plan = check::plan_program(*scene, validator::combine(*vs_iface, *fs_iface), vs->text, fs->text, diags);
  if (!plan) return std::nullopt;
  // plan_program applies the [mesh] options and uploads the normal matrix in the scene's form, as
  // `shadecheck check` does; the reference evaluates plan.request.mesh and plan.scene.
  // Coverage is read off the backend's alpha: the clear writes a value no fragment does.
  plan->request.clear_color[3] = check::kCoverageSentinelAlpha;
  return PreparedProgram{std::move(*plan), fragment_precision(*fs_iface)};
}

}  // namespace shadecheck::extremes
