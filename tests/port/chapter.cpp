#include "chapter.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "report/diagnostic.h"

namespace shadecheck::test {

const std::vector<std::string>& chapter_programs() {
  static const std::vector<std::string> programs = [] {
    std::vector<std::string> stems;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(SHADECHECK_SOURCE_DIR) + "/shaders")) {
      if (entry.path().extension() == ".vert") stems.push_back(entry.path().stem().string());
    }
    std::sort(stems.begin(), stems.end());
    return stems;
  }();
  return programs;
}

const std::vector<validator::PortTarget>& all_targets() {
  using validator::PortTarget;
  static const std::vector<PortTarget> targets = {PortTarget::Glsl120, PortTarget::Glsl330,
                                                  PortTarget::Glsl450, PortTarget::Essl100,
                                                  PortTarget::Essl300};
  return targets;
}

validator::SourceFile load_chapter_shader(const std::string& stem, validator::Stage stage) {
  const std::string relative =
      "shaders/" + stem + (stage == validator::Stage::Vertex ? ".vert" : ".frag");
  Diagnostics diags;
  auto source =
      validator::load_source(std::string(SHADECHECK_SOURCE_DIR) + "/" + relative, stage, diags);
  if (!source) throw std::runtime_error("cannot load " + relative);
  source->path = relative;  // as the CLI tests name it, so messages and headers match the goldens
  return *source;
}

std::vector<PortCase> all_port_cases() {
  std::vector<PortCase> cases;
  for (auto target : all_targets()) {
    for (const auto& stem : chapter_programs()) cases.emplace_back(target, stem);
  }
  return cases;
}

std::string port_case_name(const PortCase& c) {
  return std::string(validator::to_string(c.first)) + "_" + c.second;
}

}  // namespace shadecheck::test
