// The host side of a frame, from the scene's own helpers. Kept in its own file so that code that
// passes HostMatrices explicitly does not depend on scene/scene.cpp.
#include "reference/evaluate.h"

namespace shadecheck::reference {

HostMatrices host_matrices(const scene::Scene& scene) {
  HostMatrices h;
  h.model = scene::model_matrix(scene);
  h.view = scene::view_matrix(scene);
  h.projection = scene::projection_matrix(scene);
  h.light_directions.clear();
  for (const scene::Light& light : scene.lights)
    h.light_directions.push_back(scene::uploaded_light_direction(light));
  return h;
}

ReferenceImage evaluate(const scene::Scene& scene, const scene::Mesh& mesh,
                        const EvaluationOptions& options) {
  return evaluate(scene, mesh, host_matrices(scene), options);
}

}  // namespace shadecheck::reference
