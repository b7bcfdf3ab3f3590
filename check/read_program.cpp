#include "check/read_program.h"

#include "check/compare.h"
#include "scene/scene_reader.h"
#include "validator/reflect.h"

namespace shadecheck::check {

std::optional<ReadProgram> read_program(const std::filesystem::path& scene_file, Diagnostics& diags,
                                        const std::function<void(scene::Scene&)>& adjust) {
  auto scene = scene::read_scene(scene_file, diags);
  if (!scene) return std::nullopt;
  if (adjust) adjust(*scene);
  auto vs = validator::load_source(scene->vertex_shader.string(), validator::Stage::Vertex, diags);
  auto fs =
      validator::load_source(scene->fragment_shader.string(), validator::Stage::Fragment, diags);
  if (!vs || !fs) return std::nullopt;
  auto vs_iface = validator::reflect_shader(*vs, diags);
  auto fs_iface = validator::reflect_shader(*fs, diags);
  if (!vs_iface || !fs_iface) return std::nullopt;
  auto plan =
      plan_program(*scene, validator::combine(*vs_iface, *fs_iface), vs->text, fs->text, diags);
  if (!plan) return std::nullopt;
  // Coverage is read off the backend's alpha: the clear writes a value no fragment does.
  plan->request.clear_color[3] = kCoverageSentinelAlpha;
  return ReadProgram{std::move(*plan), fragment_precision(*fs_iface), std::move(*vs),
                     std::move(*fs)};
}

std::string fragment_precision(const validator::ShaderInterface& fragment) {
  for (const auto& v : fragment.variables) {
    const bool floating = v.type.find("vec") != std::string::npos ||
                          v.type.find("float") != std::string::npos ||
                          v.type.find("mat") != std::string::npos;
    if (floating && (v.precision == "mediump" || v.precision == "lowp")) return v.precision;
  }
  return "highp";
}

}  // namespace shadecheck::check
