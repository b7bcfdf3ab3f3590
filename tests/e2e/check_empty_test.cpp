// A run that compares no pixel shows nothing about the program: its verdict is `empty`, not a
// pass, unless the scene says that nothing is drawn.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

// The sphere with a field of view so wide that it covers no pixel centre.
std::string wide_sphere(const std::string& extra) {
  const std::string dir = make_temp_dir();
  const std::string shaders = std::string(SHADECHECK_SOURCE_DIR) + "/shaders/";
  for (const char* f :
       {"PointLightedSphere_perFragment.vert", "PointLightedSphere_perFragment.frag"}) {
    write_file(dir + "/" + f, read_file(shaders + f));
  }
  std::string scene = read_file(shaders + "PointLightedSphere_perFragment.scene.toml");
  const auto fovy = scene.find("fovy = ");
  scene.replace(fovy, scene.find('\n', fovy) - fovy, "fovy = 179.9");
  const auto canvas = scene.find("[canvas]\n");
  scene.insert(canvas + 9, extra);
  write_file(dir + "/PointLightedSphere_perFragment.scene.toml", scene);
  return dir;
}

TEST(CheckVerdicts, NothingComparedIsEmptyNotAPass) {
  for (const char* backend : {"llvmpipe", "softpipe"}) {
    const std::string dir = wide_sphere("");
    const CliRun run = run_cli({"check", dir, "--backend", backend, "--json", dir + "/r.json"});
    EXPECT_EQ(run.exit_code, 1) << run.err;
    const auto result = nlohmann::json::parse(read_file(dir + "/r.json"))["results"][0];
    EXPECT_EQ(result["verdict"], "empty") << backend;
    EXPECT_EQ(result["pixels_compared"], 0);
    EXPECT_NE(result["reason"].get<std::string>().find("nothing_drawn"), std::string::npos);
    EXPECT_NE(run.out.find("empty"), std::string::npos) << run.out;
  }
}

TEST(CheckVerdicts, NothingDrawnAsTheSceneSaysPasses) {
  const std::string dir = wide_sphere("nothing_drawn = true\n");
  const CliRun run = run_cli({"check", dir, "--backend", "softpipe", "--json", dir + "/r.json"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(read_file(dir + "/r.json"))["results"][0]["verdict"], "pass");
}

}  // namespace
}  // namespace shadecheck::test
