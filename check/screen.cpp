#include "check/screen.h"

#include <string>

#include "isolation/fault_diagnostic.h"
#include "isolation/worker_pool.h"

namespace shadecheck::check {

std::vector<std::filesystem::path> screen_scene_files(
    const std::vector<std::filesystem::path>& scene_files,
    const std::function<void(const std::filesystem::path& scene_file)>& prepare,
    Diagnostics& diags) {
  isolation::WorkerLimits limits;
  limits.workers =
      std::min(isolation::available_cores(), std::max<std::size_t>(1, scene_files.size()));
  std::vector<std::filesystem::path> usable;
  std::size_t next = 0;
  isolation::run_jobs(
      [&]() -> std::optional<std::string> {
        return next < scene_files.size() ? std::optional(std::to_string(next++)) : std::nullopt;
      },
      [&](const std::string& job) {
        prepare(scene_files[std::stoul(job)]);
        return std::string();
      },
      [&](const std::string& job, isolation::JobOutcome outcome) {
        const auto& file = scene_files[std::stoul(job)];
        if (outcome.status == isolation::JobStatus::Ok)
          usable.push_back(file);
        else
          diags.add(isolation::fault_diagnostic(file.string(), outcome, limits,
                                                "this program's shaders"));
      },
      limits);
  return usable;
}

}  // namespace shadecheck::check
