#include "check/read_program.h"

#include <fmt/format.h>

#include "check/compare.h"
#include "scene/scene_reader.h"
#include "validator/reflect.h"

namespace shadecheck::check {

namespace {

std::string version_name(int version) { return version >= 300 ? "GLSL ES 3.00" : "GLSL ES 1.00"; }

// GLSL ES 3.00 section 3.4 and WebGL 2.0 section 5: the shaders of one program share a version.
bool same_version(const scene::Scene& s, const validator::ShaderInterface& vs,
                  const validator::ShaderInterface& fs, Diagnostics& diags) {
  if ((vs.version >= 300) == (fs.version >= 300)) return true;
  diags.error(s.path.string(), 0, 0, "check-version-mismatch",
              fmt::format("{} is {} but {} is {}; a program's two shaders must be written in the "
                          "same version, so port both to #version 300 es or neither",
                          s.vertex_shader.string(), version_name(vs.version),
                          s.fragment_shader.string(), version_name(fs.version)));
  return false;
}

// The colour a WebGL 2 canvas shows, and the one the check reads, is draw buffer 0: the output at
// location 0 (a lone output without a location is there). An output elsewhere is not seen.
bool output_at_location_zero(const validator::ShaderInterface& fs, Diagnostics& diags) {
  std::vector<const validator::InterfaceVariable*> outputs;
  for (const auto& v : fs.variables)
    if (v.storage == validator::Storage::Output) outputs.push_back(&v);
  bool at_zero = false;
  for (const auto* v : outputs)
    at_zero = at_zero || v->location == 0 || (v->location < 0 && outputs.size() == 1);
  for (const auto* v : outputs) {
    if (v->location == 0 || (v->location < 0 && outputs.size() == 1)) continue;
    const std::string where =
        v->location < 0 ? "has no location" : fmt::format("is at location {}", v->location);
    if (at_zero) {
      diags.warning(fs.path, v->line, v->column, "check-fragment-output",
                    fmt::format("fragment output '{}' {}: it goes to another draw buffer than "
                                "the canvas, so only the output at location 0 is compared",
                                v->name, where));
    } else {
      diags.error(fs.path, v->line, v->column, "check-fragment-output",
                  fmt::format("fragment output '{}' {}, so nothing reaches draw buffer 0, the "
                              "canvas a WebGL 2 program draws into and the colour this check "
                              "reads: declare the colour with layout(location = 0)",
                              v->name, where));
    }
  }
  return at_zero || outputs.empty();
}

}  // namespace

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
  if (!same_version(*scene, *vs_iface, *fs_iface, diags)) return std::nullopt;
  if (!output_at_location_zero(*fs_iface, diags)) return std::nullopt;
  auto plan =
      plan_program(*scene, validator::combine(*vs_iface, *fs_iface), vs->text, fs->text, diags);
  if (!plan) return std::nullopt;
  for (const auto& v : vs_iface->variables)
    if (v.storage == validator::Storage::Attribute && v.location == 0)
      plan->request.position_at_location_0 = false;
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
