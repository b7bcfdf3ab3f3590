#include "program_set.h"

#include <filesystem>

#include "run_cli.h"

namespace shadecheck::test {

namespace fs = std::filesystem;

void make_program_set(const std::string& dir, std::size_t count) {
  fs::create_directories(dir);
  const char* chapter[] = {"LightedCube", "LightedCube_ambient", "PointLightedCube",
                           "PointLightedSphere_perFragment"};
  for (std::size_t i = 0; i < count && i < std::size(chapter); ++i) {
    for (const char* ext : {".scene.toml", ".vert", ".frag"}) {
      const std::string name = std::string(chapter[i]) + ext;
      fs::copy_file(SHADECHECK_SOURCE_DIR "/shaders/" + name, dir + "/" + name);
    }
  }
  if (count <= std::size(chapter)) return;
  // clamp_dropped names its fragment shader in the chapter's folder; here it lies beside it.
  const std::string cases = SHADECHECK_SOURCE_DIR "/tests/check_cases/clamp_dropped/";
  std::string scene = read_file(cases + "clamp_dropped.scene.toml");
  const std::string far = "../../../shaders/PointLightedSphere.frag";
  scene.replace(scene.find(far), far.size(), "PointLightedSphere.frag");
  write_file(dir + "/clamp_dropped.scene.toml", scene);
  fs::copy_file(cases + "clamp_dropped.vert", dir + "/clamp_dropped.vert");
  fs::copy_file(SHADECHECK_SOURCE_DIR "/shaders/PointLightedSphere.frag",
                dir + "/PointLightedSphere.frag");
}

}  // namespace shadecheck::test
