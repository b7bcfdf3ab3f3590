// From a scene file to the draw `check` makes of it: the scene read, its shaders loaded and
// reflected, the draw planned, coverage marked in the clear's alpha. check, check --port and
// extremes all start here, so that they run a scene the same way.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "check/plan.h"
#include "validator/source.h"

namespace shadecheck::check {

struct ReadProgram {
  ProgramPlan plan;
  std::string declared_fragment_precision;  // fragment_precision of the fragment stage
  validator::SourceFile vertex;
  validator::SourceFile fragment;
};

// nullopt, with the errors in diags, when the scene or a shader cannot be read, reflected or
// planned. `adjust`, when given, changes the scene after it is read and before it is planned
// (the extremes' host changes).
std::optional<ReadProgram> read_program(const std::filesystem::path& scene_file, Diagnostics& diags,
                                        const std::function<void(scene::Scene&)>& adjust = {});

// The fragment stage's float precision: what its float-typed interface variables carry (the
// default precision statement gives every undecorated one the same); "highp" when none says less.
std::string fragment_precision(const validator::ShaderInterface& fragment);

}  // namespace shadecheck::check
