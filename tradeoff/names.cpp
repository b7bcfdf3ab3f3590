// Names, descriptions and the defaults that come from the file system and the machine.
#include <algorithm>
#include <fstream>
#include <thread>

#include <fmt/format.h>

#include "tradeoff/sweep.h"

namespace shadecheck::tradeoff {

std::string_view to_string(SweepBackend backend) {
  switch (backend) {
    case SweepBackend::Llvmpipe:
      return "llvmpipe";
    case SweepBackend::Softpipe:
      return "softpipe";
    case SweepBackend::LlvmpipeFp32:
      return "llvmpipe-fp32";
  }
  return "llvmpipe";
}

std::optional<SweepBackend> sweep_backend_from_string(std::string_view name) {
  for (SweepBackend b : kAllBackends)
    if (to_string(b) == name) return b;
  return std::nullopt;
}

std::string_view to_string(ProgramForm form) {
  switch (form) {
    case ProgramForm::Source:
      return "source";
    case ProgramForm::PortedO0:
      return "ported -O0";
    case ProgramForm::PortedO:
      return "ported -O";
  }
  return "source";
}

std::string_view evaluation_name(scene::Evaluation evaluation) {
  return evaluation == scene::Evaluation::PerFragment ? "per-fragment" : "per-vertex";
}

std::string_view geometry_name(scene::Shape shape) {
  switch (shape) {
    case scene::Shape::Sphere:
      return "sphere";
    case scene::Shape::Mesh:
      return "mesh";
    case scene::Shape::Cube:
      break;
  }
  return "cube";
}

std::string describe(const Configuration& c) {
  std::string text =
      fmt::format("{} {}, {}", evaluation_name(c.evaluation), c.precision, to_string(c.backend));
  if (c.geometry == scene::Shape::Sphere) text += fmt::format(", {} divisions", c.divisions);
  text += fmt::format(", {} px", c.canvas);
  if (c.form != ProgramForm::Source) text += fmt::format(", {}", to_string(c.form));
  return text;
}

std::vector<std::filesystem::path> default_scenes(const std::filesystem::path& shaders_dir) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(shaders_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.ends_with(".scene.toml")) continue;
    if (name.starts_with("PointLightedSphere") || name.starts_with("PointLightedCube"))
      found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::string describe_machine() {
  std::string model = "unknown CPU";
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.starts_with("model name")) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(line.find_first_not_of(" \t", colon + 1));
      break;
    }
  }
  return fmt::format("{}, {} cores", model, std::thread::hardware_concurrency());
}

}  // namespace shadecheck::tradeoff
