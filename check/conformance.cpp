#include "check/conformance.h"

#include <chrono>

#include <fmt/format.h>

#include "check/parallel_run.h"
#include "scene/scene_reader.h"
#include "validator/reflect.h"

namespace shadecheck::check {

namespace {

// The fragment stage's float precision: what its float-typed interface variables carry (the
// default precision statement gives every undecorated one the same).
std::string fragment_precision(const validator::ShaderInterface& fragment) {
  std::string found = "highp";
  for (const auto& v : fragment.variables) {
    if (v.type.find("vec") == std::string::npos && v.type.find("float") == std::string::npos && v.type.find("mat") == std::string::npos) continue;
    if (v.precision == "mediump" || v.precision == "lowp") return v.precision;
  }
  return found;
}

std::optional<PreparedProgram> prepare(const std::filesystem::path& scene_file, Diagnostics& diags) {
  auto scene = scene::read_scene(scene_file, diags);
  if (!scene) return std::nullopt;
  auto vs = validator::load_source(scene->vertex_shader.string(), validator::Stage::Vertex, diags);
  auto fs = validator::load_source(scene->fragment_shader.string(), validator::Stage::Fragment, diags);
  if (!vs || !fs) return std::nullopt;
  auto vs_iface = validator::reflect_shader(*vs, diags);
  auto fs_iface = validator::reflect_shader(*fs, diags);
  if (!vs_iface || !fs_iface) return std::nullopt;
  const auto program = validator::combine(*vs_iface, *fs_iface);
  auto plan = plan_program(*scene, program, vs->text, fs->text, diags);
  if (!plan) return std::nullopt;
  // Coverage is read off the backend's alpha: the clear writes a value no fragment does.
  plan->request.clear_color[3] = kCoverageSentinelAlpha;
  return PreparedProgram{std::move(*plan), fragment_precision(*fs_iface)};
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
