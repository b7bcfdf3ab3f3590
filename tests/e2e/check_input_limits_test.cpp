// The documented input limits (docs/limits.md) through the CLI: at the limit the input is used,
// one past it the command names the limit, exits 2 and goes on with the rest.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

TEST(InputLimits, AShaderOfExactlyOneMebibyteIsRead) {
  const std::string dir = make_temp_dir();
  std::string text = read_file(std::string(SHADECHECK_SOURCE_DIR) + "/shaders/LightedCube.frag");
  text += std::string((1u << 20) - text.size() - 1, ' ') + "\n";
  write_file(dir + "/one-mib.frag", text);
  write_file(dir + "/huge.frag", text + " ");
  const auto run = run_cli({"lint", dir + "/one-mib.frag", dir + "/huge.frag"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.find("one-mib.frag"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("huge.frag: error: file is 1048577 bytes, over the limit of 1048576 bytes "
                         "for a shader [input]"),
            std::string::npos)
      << run.err;
}

TEST(InputLimits, AtMost4096FilesAPortAndNoLimitOnLint) {
  std::vector<std::string> args{"port", "--target", "glsl330", "--out-dir", "."};
  for (int i = 1; i <= 4097; ++i) args.push_back("f" + std::to_string(i) + ".vert");
  const auto port = run_cli(args, make_temp_dir());
  EXPECT_EQ(port.exit_code, 2);
  EXPECT_NE(port.err.find("shadecheck: error: 4097 files given; the limit is 4096 [input]"),
            std::string::npos)
      << port.err;
  EXPECT_EQ(port.err.find("no such file"), std::string::npos) << "no file is read";
  // lint streams: every missing file is reported, and the summary counts only what was checked.
  args.assign({"lint"});
  for (int i = 1; i <= 4097; ++i) args.push_back("f" + std::to_string(i) + ".vert");
  const auto lint = run_cli(args, make_temp_dir());
  EXPECT_EQ(lint.exit_code, 2);
  EXPECT_NE(lint.err.find("f4097.vert: error: no such file [input]"), std::string::npos)
      << lint.err.substr(0, 300);
  EXPECT_NE(lint.err.find("0 files checked: 4097 errors, 0 warnings"), std::string::npos);
}

TEST(InputLimits, AtMost4096ProgramsACheckAndShardsSplitMore) {
  const std::string dir = make_temp_dir();
  for (int i = 1; i <= 4097; ++i)
    write_file(dir + "/p" + std::to_string(i) + ".scene.toml", "# empty\n");
  const std::string json = dir + "/out.json";
  const auto run = run_cli({"check", dir, "--json", json});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("4097 programs to run; one command runs at most 4096 (split the set with "
                         "--shard K/N) [input]"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.err.find("p1.scene.toml"), std::string::npos) << "no scene is read";
  const auto j = nlohmann::json::parse(read_file(json));
  EXPECT_TRUE(j["results"].empty());
  // Half of them is within the limit: each scene is read (and refused, being empty).
  const auto half = run_cli({"check", dir, "--shard", "1/2"});
  EXPECT_EQ(half.exit_code, 2);
  EXPECT_EQ(half.err.find("programs to run"), std::string::npos);
  EXPECT_NE(half.err.find("p1.scene.toml"), std::string::npos);
}

TEST(InputLimits, ImagesAreAtMost4096PixelsASide) {
  const std::string dir = make_temp_dir();
  for (const char* ext : {".vert", ".frag", ".scene.toml"})
    fs::copy_file(fs::path(SHADECHECK_SOURCE_DIR) / "shaders" / (std::string("LightedCube") + ext),
                  fs::path(dir) / (std::string("LightedCube") + ext));
  std::string scene = read_file(dir + "/LightedCube.scene.toml");
  const auto at = scene.find("width = 400");
  ASSERT_NE(at, std::string::npos);
  write_file(dir + "/Wide.scene.toml", std::string(scene).replace(at, 11, "width = 4097"));
  const auto run = run_cli({"check", dir, "--backend", "llvmpipe", "--json", dir + "/out.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("Wide.scene.toml:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("error: canvas.width: must be in 1..4096, got 4097 [scene-out-of-range]"),
            std::string::npos)
      << run.err;
  const auto j = nlohmann::json::parse(read_file(dir + "/out.json"));
  ASSERT_EQ(j["results"].size(), 1u);
  EXPECT_EQ(j["results"][0]["verdict"], "pass");
}

}  // namespace
}  // namespace shadecheck::test
