// Preparing one extreme scene for a run: the scene read, the host's change applied in double,
// the program bound by check::plan_program (which applies the [mesh] options and the scene's
// normal-matrix form, as `shadecheck check` does), so that backend and reference see the same
// inputs.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "check/plan.h"
#include "extremes/catalogue.h"
#include "report/diagnostic.h"
#include "scene/scene.h"

namespace shadecheck::extremes {

// Camera-relative coordinates, as a host does it in double: the eye is subtracted from the
// model matrix (a translation by -eye applied last), from the light's position and from the
// view, which then looks from the origin. The image is the same; the numbers the shader sees
// are small, so lightPos - worldPos no longer cancels two large values.
scene::Scene camera_relative(scene::Scene scene);

// The scene with its normal matrix computed in the cofactor form (reference/lighting.h).
scene::Scene with_cofactor_normal_matrix(scene::Scene scene);

scene::Scene with_host_change(scene::Scene scene, HostChange change);

struct PreparedProgram {
  check::ProgramPlan plan;  // plan.scene is the scene as changed; plan.request what is drawn
  std::string declared_fragment_precision;
};

// Everything that goes wrong is an error in `diags`, and nullopt.
std::optional<PreparedProgram> prepare_program(const std::filesystem::path& scene_file,
                                               HostChange change, Diagnostics& diags);

}  // namespace shadecheck::extremes
