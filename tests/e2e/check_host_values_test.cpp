// What the host computes for a draw, through the CLI: the limit a draw runs under and how its
// message says to raise it, and scene values the host would upload as a float that is not finite.
#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

// A fresh folder holding LightedCube, its scene's text `from` replaced by `to`.
std::string lighted_cube(const std::string& from = "", const std::string& to = "") {
  const std::string dir = make_temp_dir();
  for (const char* ext : {".vert", ".frag"})
    fs::copy_file(fs::path(SHADECHECK_SOURCE_DIR) / "shaders" / (std::string("LightedCube") + ext),
                  fs::path(dir) / (std::string("LightedCube") + ext));
  std::string scene =
      read_file(std::string(SHADECHECK_SOURCE_DIR) + "/shaders/LightedCube.scene.toml");
  if (!from.empty()) {
    const auto at = scene.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) scene.replace(at, from.size(), to);
  }
  write_file(dir + "/LightedCube.scene.toml", scene);
  return dir;
}

// The 1-based line of the scene that starts with `text`.
int line_of(const std::string& dir, const std::string& text) {
  const std::string scene = read_file(dir + "/LightedCube.scene.toml");
  const auto at = scene.find("\n" + text);
  if (at == std::string::npos) return 0;
  return 2 + static_cast<int>(
                 std::count(scene.begin(), scene.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

TEST(CheckHostValues, ATimeoutNamesTheLimitAndTheOptionThatRaisesIt) {
  const std::string dir = lighted_cube();
  const auto run = run_cli(
      {"check", dir, "--backend", "llvmpipe", "--timeout", "0.001", "--json", dir + "/out.json"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(
      run.err.find(
          "the llvmpipe draw did not finish within 0.001 s (the limit --timeout set; raise it with "
          "--timeout SECONDS); its process was killed"),
      std::string::npos)
      << run.err;
  const auto j = nlohmann::json::parse(read_file(dir + "/out.json"));
  EXPECT_EQ(j["results"][0]["verdict"], "timeout");
}

TEST(CheckHostValues, AHugeLightDirectionIsNormalisedWithoutOverflow) {
  // Its length squared is infinite in double; the direction is still (1, 1, 1) normalised.
  const std::string dir =
      lighted_cube("direction = [0.5, 3.0, 4.0]", "direction = [1e308, 1e308, 1e308]");
  const auto run = run_cli({"check", dir, "--backend", "llvmpipe", "--json", dir + "/out.json"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(read_file(dir + "/out.json"));
  ASSERT_EQ(j["results"].size(), 1u);
  EXPECT_EQ(j["results"][0]["verdict"], "pass") << j["results"][0].dump(1);
  EXPECT_EQ(run.err.find("unbounded"), std::string::npos) << run.err;
}

TEST(CheckHostValues, ADirectionUploadedAsWrittenBeyondFloatIsRefusedAtItsLine) {
  const std::string dir = lighted_cube("direction = [0.5, 3.0, 4.0]\nnormalize = true",
                                       "direction = [1e308, 1e308, 1e308]\nnormalize = false");
  const auto run = run_cli({"check", dir, "--backend", "llvmpipe"});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  const int line = line_of(dir, "direction =");
  ASSERT_GT(line, 0);
  EXPECT_NE(
      run.err.find(
          dir + "/LightedCube.scene.toml:" + std::to_string(line) +
          ":13: error: light.direction: component 0 is 1e+308, beyond float's largest value "
          "(3.402823e+38): the host uploads the light direction uniform as float, which would make "
          "it infinite [scene-out-of-range]"),
      std::string::npos)
      << run.err;
}

TEST(CheckHostValues, AModelStepBeyondFloatIsRefusedAtItsStep) {
  const std::string dir = lighted_cube("steps = []",
                                       "steps = [\n  { rotate = 10.0, axis = [0.0, 1.0, 0.0] },\n"
                                       "  { translate = [1e39, 0.0, 0.0] },\n]");
  const auto run = run_cli({"check", dir, "--backend", "llvmpipe"});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  const int line = line_of(dir, "  { translate");
  ASSERT_GT(line, 0);
  EXPECT_NE(
      run.err.find(
          "LightedCube.scene.toml:" + std::to_string(line) +
          ":3: error: model.steps[1]: with this step the model matrix is beyond float's range"),
      std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace shadecheck::test
