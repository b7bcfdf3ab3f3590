// The check's parent reads each program's shaders with glslang (and, for check --port, ports
// them with SPIRV-Cross) in its own process. A shader that crashes one of them there would take
// every other program's results with it, so each scene is first prepared once in a worker
// process (isolation/worker_pool.h), and only the scenes whose preparation came back are
// prepared again in the caller.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "report/diagnostic.h"

namespace shadecheck::check {

// The scene files whose `prepare` returned in a worker, in order; each of the others gets one
// front-end-crash, front-end-timeout or front-end-out-of-memory error in `diags`. What prepare
// reports is left to the caller's own run. Precondition: the caller runs no other thread.
std::vector<std::filesystem::path> screen_scene_files(
    const std::vector<std::filesystem::path>& scene_files,
    const std::function<void(const std::filesystem::path& scene_file)>& prepare,
    Diagnostics& diags);

}  // namespace shadecheck::check
