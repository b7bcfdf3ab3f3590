#include "check/conformance.h"

#include <chrono>

#include <fmt/format.h>

#include "check/parallel_run.h"
#include "check/read_program.h"
#include "scene/scene_reader.h"
#include "validator/reflect.h"

namespace shadecheck::check {

namespace {

std::optional<PreparedProgram> prepare(const std::filesystem::path& scene_file, Diagnostics& diags) {
  auto read = read_program(scene_file, diags);
  if (!read) return std::nullopt;
  return PreparedProgram{std::move(read->plan), std::move(read->declared_fragment_precision)};
}

}  // namespace

CheckResult run_check(const std::filesystem::path& dir, const CheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CheckResult result;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    result.diagnostics.error(dir.string(), 0, 0, "input", "not a directory of programs");
    result.input_error = true;
    return result;
  }
  auto scene_files = scene::find_scene_files(dir);
  if (scene_files.empty()) {
    result.diagnostics.error(dir.string(), 0, 0, "input", "no *.scene.toml files: nothing to check");
    result.input_error = true;
  }
  if (options.shard) {  // a shard may be empty; only an empty directory is an error
    result.shard = ShardInfo{*options.shard, scene_files.size(), program_set_digest(scene_files)};
    scene_files = select_shard(std::move(scene_files), *options.shard);
  }
  std::vector<PreparedProgram> programs;
  for (const auto& file : scene_files) {
    if (auto p = prepare(file, result.diagnostics)) programs.push_back(std::move(*p));
    else result.input_error = true;
  }
  run_programs(programs, options, result);
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace shadecheck::check
