// Bad input gets a clear message and the right exit code, never a crash, hang or stray file.
#include <filesystem>

#include <gtest/gtest.h>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

class BadInput : public ::testing::Test {
 protected:
  std::string dir = make_temp_dir();
  std::string file(const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    write_file(path, text);
    return path;
  }
};

TEST_F(BadInput, EmptyFile) {
  const auto run = run_cli({"lint", file("empty.frag", "")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("empty.frag: error: file is empty: there is no shader to check [input]"),
            std::string::npos)
      << run.err;
}

TEST_F(BadInput, BinaryGarbage) {
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 7919) % 256);
  const auto run = run_cli({"lint", file("garbage.vert", garbage)});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("NUL byte"), std::string::npos) << run.err;
}

TEST_F(BadInput, InvalidUtf8) {
  const auto run = run_cli(
      {"lint", file("latin1.frag", "precision mediump float;\n// caf\xe9\nvoid main() {}\n")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("latin1.frag:2:7: error: file is not valid UTF-8 [input]"),
            std::string::npos)
      << run.err;
}

TEST_F(BadInput, TenMegabyteFile) {
  const auto run = run_cli({"lint", file("huge.frag", std::string(10 * 1024 * 1024, ' '))});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("over the limit of 1048576 bytes"), std::string::npos) << run.err;
}

TEST_F(BadInput, MissingFile) {
  const auto run = run_cli({"lint", dir + "/nope.vert"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("nope.vert: error: no such file [input]"), std::string::npos) << run.err;
}

TEST_F(BadInput, DirectoryWithoutShaders) {
  const std::string empty = make_temp_dir();
  write_file(empty + "/notes.txt", "no shader here");
  const auto run = run_cli({"lint", empty});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(
      run.err.find(
          empty +
          ": error: no shader files (*.vert, *.frag, or --include GLOB) in this directory [input]"),
      std::string::npos)
      << run.err;
  // compile takes one file, and a directory is not one.
  const auto compile = run_cli({"compile", empty, "-o", empty + "/x.spv"});
  EXPECT_EQ(compile.exit_code, 2);
  EXPECT_NE(compile.err.find("is a directory, not a shader file"), std::string::npos)
      << compile.err;
}

TEST_F(BadInput, UnknownFlag) {
  const auto run = run_cli({"lint", "--frobnicate", "shaders/LightedCube.vert"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--frobnicate"), std::string::npos) << run.err;
}

TEST_F(BadInput, UnknownStageExtension) {
  const auto run = run_cli({"lint", file("shader.glsl", "void main() {}\n")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("use .vert or .frag, or -S vert|frag"), std::string::npos);
  EXPECT_EQ(run_cli({"lint", "-S", "vert", dir + "/shader.glsl"}).exit_code, 0);
}

TEST_F(BadInput, OtherFilesAreStillChecked) {
  const auto run = run_cli({"lint", dir + "/nope.vert", "shaders/LightedCube.vert",
                            file("bad.frag", "void main() { x; }\n")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("bad.frag:1:15: error: 'x': undeclared identifier [glsl-compile]"),
            std::string::npos)
      << run.err;
}

TEST_F(BadInput, CompileOfABrokenShaderLeavesNoFile) {
  const std::string out = dir + "/out.spv";
  const auto run = run_cli(
      {"compile", file("bad.frag", "precision mediump float;\nvoid main() { gl_FragColor = x; }\n"),
       "-o", out});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BadInput, CompileIntoAMissingDirectoryFailsCleanly) {
  const auto run =
      run_cli({"compile", "shaders/LightedCube.vert", "-o", dir + "/no/such/dir/out.spv"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("[output]"), std::string::npos) << run.err;
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_FALSE(e.path().filename().string().starts_with(".out.spv"));
}

TEST_F(BadInput, CompileKeepsAnEarlierOutputWhenItFails) {
  const std::string out = file("keep.spv", "earlier");
  run_cli({"compile", file("bad.vert", "void main() { y; }\n"), "-o", out});
  EXPECT_EQ(read_file(out), "earlier");
}

}  // namespace
}  // namespace shadecheck::test
