// A small directory of programs for the --jobs and --shard tests: chapter programs that pass
// and one broken variant that fails, each self-contained (shaders beside the scene).
#pragma once

#include <cstddef>
#include <string>

namespace shadecheck::test {

// The first `count` (at most 5) of LightedCube, LightedCube_ambient, PointLightedCube,
// PointLightedSphere_perFragment and clamp_dropped, the check's (file-name) order; only the
// last fails.
void make_program_set(const std::string& dir, std::size_t count = 5);

}  // namespace shadecheck::test
