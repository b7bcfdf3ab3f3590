// Input that could make an output ill-formed or make shadecheck block, through the CLI: a path
// that is not valid UTF-8 in every lint format, a shader that is not well-formed UTF-8 beside a
// good one, and shaders and scenes that are FIFOs or devices rather than regular files.
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kWhy =
    ", not a regular file: shadecheck reads only regular files, so that it never blocks or reads "
    "without end";

class HostileInput : public ::testing::Test {
 protected:
  std::string dir = make_temp_dir();
  // tests/lint_cases/unused.bad.vert (three warnings) under a name that is not valid UTF-8.
  std::string badly_named() {
    const std::string path = dir + "/bad\xFF\xC0name.vert";
    write_file(path, read_file(SHADECHECK_SOURCE_DIR "/tests/lint_cases/unused.bad.vert"));
    return path;
  }
  std::string fifo(const std::string& name) {
    const std::string path = dir + "/" + name;
    EXPECT_EQ(mkfifo(path.c_str(), 0600), 0) << std::strerror(errno);
    return path;
  }
};

TEST_F(HostileInput, APathThatIsNotUtf8IsEscapedInJson) {
  const auto run = run_cli({"lint", "--format", "json", badly_named()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["diagnostics"].size(), 3u);
  for (const auto& d : j["diagnostics"]) EXPECT_EQ(d["file"], dir + "/bad\\xFF\\xC0name.vert");
}

TEST_F(HostileInput, APathThatIsNotUtf8IsEscapedInSarifAndCodeQuality) {
  const std::string path = badly_named();
  const auto sarif = run_cli({"lint", "--format", "sarif", path});
  EXPECT_EQ(sarif.exit_code, 0) << sarif.err;
  const auto s = nlohmann::json::parse(sarif.out);
  ASSERT_EQ(s["runs"][0]["results"].size(), 3u);
  const std::string uri =
      s["runs"][0]["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"];
  EXPECT_TRUE(uri.ends_with("/bad%5CxFF%5CxC0name.vert")) << uri;
  const auto quality = run_cli({"lint", "--format", "codequality", path});
  EXPECT_EQ(quality.exit_code, 0) << quality.err;
  const auto q = nlohmann::json::parse(quality.out);
  ASSERT_EQ(q.size(), 3u);
  EXPECT_TRUE(q[0]["location"]["path"].get<std::string>().ends_with("/bad\\xFF\\xC0name.vert"));
}

TEST_F(HostileInput, APathThatIsNotUtf8IsEscapedInText) {
  const auto run = run_cli({"lint", badly_named()});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.err.find(dir + "/bad\\xFF\\xC0name.vert:1:16: warning:"), std::string::npos)
      << run.err;
  EXPECT_EQ(run.err.find("\xFF"), std::string::npos);
}

// The bytes F0 89 90 96 (F0 must be followed by 90..BF) in one file: that file is refused, the
// other is still linted, and the JSON document is whole.
TEST_F(HostileInput, AnOverlongSequenceIsRefusedAndTheJsonStaysWhole) {
  const std::string bad = dir + "/overlong.frag";
  write_file(bad,
             "precision mediump float;\nvoid main() {\n  gl_FragColor = vec4(1.0) * "
             "\xF0\x89\x90\x96;\n}\n");
  const auto run = run_cli({"lint", "--format", "json", bad, "tests/lint_cases/unused.bad.vert"});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(run.err.find("internal error"), std::string::npos) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["diagnostics"].size(), 4u) << j.dump(1);
  const auto& d = j["diagnostics"][0];
  EXPECT_EQ(d["file"], bad);
  EXPECT_EQ(d["line"], 3);
  EXPECT_EQ(d["column"], 30);
  EXPECT_EQ(d["message"], "file is not valid UTF-8");
  EXPECT_EQ(d["rule"], "input");
  EXPECT_EQ(j["diagnostics"][1]["file"], "tests/lint_cases/unused.bad.vert");
}

TEST_F(HostileInput, LintRefusesAFifoByName) {
  const auto run = run_cli({"lint", fifo("pipe.frag")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("pipe.frag: error: is a FIFO" + std::string(kWhy) + " [input]"),
            std::string::npos)
      << run.err;
}

TEST_F(HostileInput, LintRefusesACharacterDeviceByName) {
  const auto run = run_cli({"lint", "-S", "frag", "/dev/zero"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(
      run.err.find("/dev/zero: error: is a character device" + std::string(kWhy) + " [input]"),
      std::string::npos)
      << run.err;
}

class HostileCheck : public HostileInput {
 protected:
  void SetUp() override {
    for (const char* ext : {".vert", ".frag", ".scene.toml"}) {
      fs::copy_file(
          fs::path(SHADECHECK_SOURCE_DIR) / "shaders" / (std::string("LightedCube") + ext),
          fs::path(dir) / (std::string("LightedCube") + ext));
    }
  }
  // LightedCube's scene as Pipe.scene.toml, its vertex shader `vertex`.
  void add_scene_with_vertex(const std::string& vertex) {
    std::string scene = read_file(dir + "/LightedCube.scene.toml");
    const std::string from = "vertex = \"LightedCube.vert\"";
    const auto at = scene.find(from);
    ASSERT_NE(at, std::string::npos);
    scene.replace(at, from.size(), "vertex = \"" + vertex + "\"");
    write_file(dir + "/Pipe.scene.toml", scene);
  }
};

TEST_F(HostileCheck, AShaderThatIsAFifoIsNamedAsOne) {
  fifo("pipe.vert");
  add_scene_with_vertex("pipe.vert");
  const auto run = run_cli({"check", dir, "--backend", "llvmpipe", "--json", dir + "/out.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("program.vertex: shader file 'pipe.vert' is a FIFO" + std::string(kWhy) +
                         " [scene-shader-not-found]"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.err.find("not found"), std::string::npos) << run.err;
  const auto j = nlohmann::json::parse(read_file(dir + "/out.json"));
  ASSERT_EQ(j["results"].size(), 1u);  // LightedCube is still checked
  EXPECT_EQ(j["results"][0]["verdict"], "pass");
}

TEST_F(HostileCheck, AShaderThatIsADeviceIsNamedAsOne) {
  add_scene_with_vertex("/dev/zero");
  const auto run = run_cli({"check", dir, "--backend", "llvmpipe"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("shader file '/dev/zero' is a character device" + std::string(kWhy)),
            std::string::npos)
      << run.err;
}

// A FIFO named like a scene in the folder is refused by name, not passed over.
TEST_F(HostileCheck, ASceneThatIsAFifoIsNamedAsOne) {
  fifo("Pipe.scene.toml");
  const auto run = run_cli({"check", dir, "--backend", "llvmpipe", "--json", dir + "/out.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("Pipe.scene.toml: error: cannot read scene file: is a FIFO" +
                         std::string(kWhy) + " [scene-unreadable]"),
            std::string::npos)
      << run.err;
  const auto j = nlohmann::json::parse(read_file(dir + "/out.json"));
  ASSERT_EQ(j["results"].size(), 1u);
  EXPECT_EQ(j["results"][0]["program"], "LightedCube");
}

}  // namespace
}  // namespace shadecheck::test
