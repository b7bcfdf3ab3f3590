#include "extremes/host_change.h"

#include <fmt/format.h>

#include "check/compare.h"
#include "check/read_program.h"
#include "scene/scene_reader.h"
#include "validator/reflect.h"

namespace shadecheck::extremes {

scene::Scene camera_relative(scene::Scene s) {
  const glm::dvec3 eye = s.camera.eye;
  scene::Transform shift;
  shift.kind = scene::Transform::Kind::Translate;
  shift.vector = -eye;
  // Matrix4's steps multiply on the right, so a first step acts last: M' = T(-eye) * M.
  s.model_transforms.insert(s.model_transforms.begin(), shift);
  s.camera.center -= eye;
  s.camera.eye = glm::dvec3(0.0);
  for (scene::Light& light : s.lights)
    if (light.kind != scene::LightKind::Directional) light.position -= eye;
  return s;
}

scene::Scene with_cofactor_normal_matrix(scene::Scene s) {
  s.model.normal_matrix_form = scene::NormalMatrixForm::Cofactor;
  return s;
}

scene::Scene with_host_change(scene::Scene s, HostChange change) {
  switch (change) {
    case HostChange::None:
      return s;
    case HostChange::CameraRelative:
      return camera_relative(std::move(s));
    case HostChange::CofactorNormalMatrix:
      return with_cofactor_normal_matrix(std::move(s));
    case HostChange::UnitNormals:
      s.mesh.normalize_normals = true;
      return s;
    case HostChange::CullBackFaces:
      s.cull_face = scene::CullFace::Back;
      return s;
  }
  return s;
}

std::optional<PreparedProgram> prepare_program(const std::filesystem::path& scene_file,
                                               HostChange change, Diagnostics& diags) {
  // read_program plans as `shadecheck check` does: the [mesh] options applied, the normal matrix
  // uploaded in the scene's form; the reference evaluates plan.request.mesh and plan.scene.
  auto read = check::read_program(
      scene_file, diags, [change](scene::Scene& s) { s = with_host_change(std::move(s), change); });
  if (!read) return std::nullopt;
  return PreparedProgram{std::move(read->plan), std::move(read->declared_fragment_precision)};
}

}  // namespace shadecheck::extremes
