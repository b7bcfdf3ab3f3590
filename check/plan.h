// The plan of one conformance run: from a scene and the program's active interface to the
// exact draw a backend makes. It binds what the program uses and nothing more.
#pragma once

#include <optional>
#include <string>

#include "report/diagnostic.h"
#include "runner/draw_request.h"
#include "scene/scene.h"
#include "validator/interface.h"

namespace shadecheck::check {

struct ProgramPlan {
  scene::Scene scene;
  validator::ProgramInterface interface;
  runner::DrawRequest request;
};

// Binds every statically used attribute and uniform from the scene. A used name the scene
// cannot supply is an error naming it (rule "bind-missing"); a scene value the program does
// not use is a warning ("bind-unused"). Varyings the vertex stage writes are captured. The
// normal matrix is uploaded in the form the scene's host computes it (LightingModel's
// normal_matrix_form); the mesh is scene_mesh's.
std::optional<ProgramPlan> plan_program(const scene::Scene& scene, const validator::ProgramInterface& interface,
                                        std::string vertex_source, std::string fragment_source,
                                        Diagnostics& diags);

// The mesh the scene draws (the chapter's cube or the samples' sphere), in the base colour, with
// the scene's [mesh] options applied (scene::apply_mesh_options).
scene::Mesh scene_mesh(const scene::Scene& scene);

}  // namespace shadecheck::check
