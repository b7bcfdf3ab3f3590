// The plan of one conformance run: from a scene and the program's active interface to the
// exact draw a backend makes. It binds what the program uses and nothing more.
#pragma once

#include <optional>
#include <string>

#include "check/vertex_outputs.h"
#include "report/diagnostic.h"
#include "runner/draw_request.h"
#include "scene/scene.h"
#include "validator/interface.h"

namespace shadecheck::check {

struct ProgramPlan {
  scene::Scene scene;
  validator::ProgramInterface interface;
  runner::DrawRequest request;
  VertexOutputNames outputs;  // the varyings compared with the reference's vertex outputs
};

// Binds every statically used attribute and uniform from the scene. A used name the scene
// cannot supply is an error naming it (rule "bind-missing"); a scene value the program does
// not use is a warning ("bind-unused"). Varyings the vertex stage writes are captured, and those
// bound to world_normal, world_position or vertex_color compared (a varying bound to another
// semantic, or another name bound to one of those, is "bind-missing"). The
// normal matrix is uploaded in the form the scene's host computes it (LightingModel's
// normal_matrix_form); the mesh is scene_mesh's.
std::optional<ProgramPlan> plan_program(const scene::Scene& scene,
                                        const validator::ProgramInterface& interface,
                                        std::string vertex_source, std::string fragment_source,
                                        Diagnostics& diags);

// The default limit of one draw, which grows with its work: kBaseTimeoutSeconds (a child's start
// and a small canvas with room to spare) plus kTimeoutSecondsPerMegapixel per million pixels of
// the canvas and kTimeoutSecondsPerMillionVertices per million vertices of the mesh. The costs
// are softpipe's, the slower backend, measured here with a margin (docs/limits.md).
inline constexpr double kBaseTimeoutSeconds = 5.0;
inline constexpr double kTimeoutSecondsPerMegapixel = 3.0;
inline constexpr double kTimeoutSecondsPerMillionVertices = 40.0;
double default_draw_timeout(const runner::DrawRequest& request);

// Sets request's limit and the note its timeout message quotes: `given_seconds` when above 0
// (the user's --timeout), else default_draw_timeout's, both naming --timeout as the way to raise
// it.
void set_draw_timeout(runner::DrawRequest& request, double given_seconds);

// The mesh the scene draws (the chapter's cube or the samples' sphere), in the base colour, with
// the scene's [mesh] options applied (scene::apply_mesh_options).
scene::Mesh scene_mesh(const scene::Scene& scene);

}  // namespace shadecheck::check
