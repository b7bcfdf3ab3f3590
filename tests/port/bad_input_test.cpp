// Bad input: each gets a clear message, exit 1 (the shader cannot be ported) or 2 (usage,
// unreadable input, unwritable output), and no output file, not even a half-written one; an
// earlier file at the output path stays as it was.
#include <filesystem>

#include <gtest/gtest.h>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

TEST(PortBadInput, UnknownTargetIsAUsageError) {
  const std::string dir = make_temp_dir();
  const CliRun run =
      run_cli({"port", "shaders/LightedCube.vert", "--target", "glsl999", "-o", dir + "/x.vert"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(
      run.err.find("unknown target 'glsl999'; choose glsl120|glsl330|glsl450|essl100|essl300"),
      std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(dir + "/x.vert"));
}

TEST(PortBadInput, MissingTargetIsAUsageError) {
  const CliRun run = run_cli({"port", "shaders/LightedCube.vert"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--target is required"), std::string::npos) << run.err;
}

TEST(PortBadInput, FailingShaderWritesNothing) {
  const std::string dir = make_temp_dir();
  const std::string out = dir + "/e.vert";
  const CliRun run = run_cli(
      {"port", "shaders/errata/LightedCube_ambient.vert", "--target", "glsl330", "-o", out});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("shaders/errata/LightedCube_ambient.vert:15:25: error: 'lightDirection': "
                         "undeclared identifier "
                         "[glsl-compile]"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_FALSE(fs::exists(out));
}

// One bad shader among good ones: all or nothing, so the good ones are not written either.
TEST(PortBadInput, OneFailureWritesNoFileAtAll) {
  const std::string dir = make_temp_dir();
  const CliRun run =
      run_cli({"port", "shaders/LightedCube.vert", "shaders/LightedCube.frag",
               "shaders/errata/LightedCube_ambient.vert", "--target", "glsl120", "--out-dir", dir});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(PortBadInput, ExistingOutputStaysOnFailure) {
  const std::string dir = make_temp_dir();
  const std::string out = dir + "/keep.vert";
  write_file(out, "earlier\n");
  const CliRun run = run_cli(
      {"port", "shaders/errata/LightedCube_ambient.vert", "--target", "essl300", "-o", out});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(read_file(out), "earlier\n");
}

TEST(PortBadInput, OutputIntoMissingDirectory) {
  const std::string dir = make_temp_dir() + "/missing";
  const CliRun run =
      run_cli({"port", "shaders/LightedCube.vert", "--target", "glsl330", "-o", dir + "/x.vert"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("cannot create a file here: No such file or directory [output]"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(dir));
  const CliRun to_dir =
      run_cli({"port", "shaders/LightedCube.vert", "--target", "glsl330", "--out-dir", dir});
  EXPECT_EQ(to_dir.exit_code, 2);
  EXPECT_NE(to_dir.err.find("the output directory does not exist [output]"), std::string::npos)
      << to_dir.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(PortBadInput, OneOutputForSeveralFiles) {
  const std::string dir = make_temp_dir();
  const CliRun run = run_cli({"port", "shaders/LightedCube.vert", "shaders/LightedCube.frag",
                              "--target", "glsl330", "-o", dir + "/x.glsl"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("-o names one file but 2 shaders were given; use --out-dir"),
            std::string::npos)
      << run.err;
  EXPECT_TRUE(fs::is_empty(dir));
  const CliRun both = run_cli({"port", "shaders/LightedCube.vert", "--target", "glsl330", "-o",
                               dir + "/x", "--out-dir", dir});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(PortBadInput, RefusesToOverwriteItsSource) {
  const std::string dir = make_temp_dir();
  fs::copy_file(std::string(SHADECHECK_SOURCE_DIR) + "/shaders/LightedCube.vert",
                dir + "/LightedCube.vert");
  const std::string before = read_file(dir + "/LightedCube.vert");
  const CliRun run =
      run_cli({"port", "LightedCube.vert", "--target", "glsl330", "--out-dir", "."}, dir);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("would overwrite its own source"), std::string::npos) << run.err;
  EXPECT_EQ(read_file(dir + "/LightedCube.vert"), before);
}

TEST(PortBadInput, TwoPortsOntoOneFile) {
  const std::string dir = make_temp_dir();
  const CliRun run = run_cli({"port", "shaders/LightedCube.vert",
                              "tests/port/inputs/../../../shaders/LightedCube.vert", "--target",
                              "glsl330", "--out-dir", dir});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("would be ported to this file [usage]"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(PortBadInput, UnreadableInput) {
  const CliRun run = run_cli({"port", "shaders/NoSuchShader.vert", "--target", "glsl330"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("shaders/NoSuchShader.vert: error: no such file [input]"),
            std::string::npos)
      << run.err;
}

// A name WebGL accepts but SPIRV-Cross's output cannot keep: the interface would
// change under the host code, so the port fails and says which name and why.
TEST(PortBadInput, NameTheTargetCannotKeep) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/samp.frag",
             "precision mediump float;\nuniform float sample;\nvoid main() {\n  gl_FragColor = "
             "vec4(sample);\n}\n");
  // SPIRV-Cross's list of reserved names is the same for every version, so even ES 1.00, where
  // 'sample' is an ordinary name, would get '_sample'.
  for (const char* target : {"glsl120", "glsl330", "glsl450", "essl100", "essl300"}) {
    const CliRun run = run_cli({"port", "samp.frag", "--target", target, "-o", "out.frag"}, dir);
    EXPECT_EQ(run.exit_code, 1) << target;
    EXPECT_NE(
        run.err.find("samp.frag:2:15: error: uniform 'sample' would be named '_sample' in the"),
        std::string::npos)
        << run.err;
    EXPECT_NE(run.err.find("rename it in the source to port it [port-interface]"),
              std::string::npos)
        << run.err;
    EXPECT_FALSE(fs::exists(dir + "/out.frag"));
  }
}

}  // namespace
}  // namespace shadecheck::test

namespace shadecheck::test {
namespace {

// After spirv-opt -O, SPIRV-Cross's ES 1.00 loops can break Appendix A. The port is linted
// again for WebGL 1, so that output is refused (exit 1, nothing written), while the
// unoptimised port of the same shader keeps the loop's form and passes.
TEST(PortBadInput, OptimisedLoopThatBreaksAppendixA) {
  const std::string dir = make_temp_dir();
  const CliRun optimised = run_cli({"port", "-O", "tests/port/inputs/lights_loop.frag", "--target",
                                    "essl100", "-o", dir + "/l.frag"});
  EXPECT_EQ(optimised.exit_code, 1);
  EXPECT_NE(
      optimised.err.find("tests/port/inputs/lights_loop.frag: error: the essl100 port, line "),
      std::string::npos)
      << optimised.err;
  EXPECT_NE(optimised.err.find("[appendix-a-loop] [port-lint]"), std::string::npos)
      << optimised.err;
  EXPECT_FALSE(fs::exists(dir + "/l.frag"));
  const CliRun plain = run_cli(
      {"port", "tests/port/inputs/lights_loop.frag", "--target", "essl100", "-o", dir + "/l.frag"});
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(read_file(dir + "/l.frag").find("for (int i = 0; i < 4; i++)"), std::string::npos);
  // Desktop GLSL has no Appendix A: the optimised loop is fine there.
  const CliRun desktop =
      run_cli({"port", "-O", "tests/port/inputs/lights_loop.frag", "--target", "glsl120"});
  EXPECT_EQ(desktop.exit_code, 0) << desktop.err;
}

}  // namespace
}  // namespace shadecheck::test
