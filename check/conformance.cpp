#include "check/conformance.h"

#include <chrono>

#include <fmt/format.h>

#include "check/fidelity.h"
#include "check/parallel_run.h"
#include "check/program_set.h"
#include "check/read_program.h"
#include "check/screen.h"
#include "validator/reflect.h"

namespace shadecheck::check {

namespace {

std::optional<PreparedProgram> prepare(const std::filesystem::path& scene_file,
                                       Diagnostics& diags) {
  auto read = read_program(scene_file, diags);
  if (!read) return std::nullopt;
  return PreparedProgram{std::move(read->plan), std::move(read->declared_fragment_precision)};
}

}  // namespace

CheckResult run_check(const std::filesystem::path& dir, const CheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CheckResult result;
  ProgramSet set = program_set(dir, options.shard, result.diagnostics);
  result.input_error = set.input_error;
  result.shard = std::move(set.shard);
  std::vector<PreparedProgram> programs;
  const auto screened = screen_scene_files(
      set.scene_files,
      [](const std::filesystem::path& file) {
        Diagnostics ignored;
        prepare(file, ignored);
      },
      result.diagnostics);
  if (screened.size() < set.scene_files.size()) result.input_error = true;
  for (const auto& file : screened) {
    if (auto p = prepare(file, result.diagnostics))
      programs.push_back(std::move(*p));
    else
      result.input_error = true;
  }
  run_programs(programs, options, result);
  if (options.strict) apply_strict(result);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace shadecheck::check
