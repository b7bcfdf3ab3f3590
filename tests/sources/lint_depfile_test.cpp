// lint's make rules: one a linted file, naming the files it was read from with its #includes,
// for a build that lints a shader again when a file it includes changes.
#include <chrono>
#include <filesystem>

#include <gtest/gtest.h>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

const std::string kCli = SHADECHECK_CLI;

class LintDepfile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = make_temp_dir();
    std::filesystem::create_directories(dir_ + "/my chunks");
    write_file(dir_ + "/my chunks/lambert #1$.glsl",
               "float lambert(vec3 n) { return max(dot(vec3(0.0, 0.0, 1.0), n), 0.0); }\n");
    write_file(dir_ + "/lit.frag",
               "#extension GL_GOOGLE_include_directive : enable\n"
               "precision mediump float;\n"
               "#include \"my chunks/lambert #1$.glsl\"\n"
               "varying vec3 v_Normal;\n"
               "void main() { gl_FragColor = vec4(vec3(lambert(v_Normal)), 1.0); }\n");
    write_file(dir_ + "/flat.frag",
               "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n");
  }
  std::string dir_;
};

TEST_F(LintDepfile, MWritesOneRuleAFileWithItsIncludesAndLintsNothing) {
  // The include is refused under WebGL unless allowed; the shader's own mistake is not looked for.
  write_file(dir_ + "/flat.frag", "void main() { gl_FragColor = vec4(1.0); }\n");
  const auto run = run_cli({"lint", "-M", "--allow-include", "lit.frag", "flat.frag"}, dir_);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out,
            "lit.frag.lint: lit.frag \\\n  my\\ chunks/lambert\\ \\#1$$.glsl\n"
            "flat.frag.lint: flat.frag\n");
  EXPECT_EQ(run.err, "");
  // Without -M the same fragment shader lacks its default precision.
  EXPECT_NE(run_cli({"lint", "flat.frag"}, dir_).err.find("missing-default-precision"),
            std::string::npos);
}

TEST_F(LintDepfile, MDLintsAndWritesTheRulesForMakeAndNinja) {
  const auto run = run_cli(
      {"lint", "--allow-include", "lit.frag", "-MD", "-MF", "lit.d", "-MT", "lit.stamp"}, dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("1 file checked"), std::string::npos) << run.err;
  EXPECT_EQ(read_file(dir_ + "/lit.d"),
            "lit.stamp: lit.frag \\\n  my\\ chunks/lambert\\ \\#1$$.glsl\n");
  // make finds every prerequisite the rule names; a wrongly escaped one would stop it.
  write_file(dir_ + "/Makefile", "lit.stamp:\n\t@echo linted\ninclude lit.d\n");
  const auto make = run_command({"make", "-s", "-B", "lit.stamp"}, dir_);
  EXPECT_EQ(make.exit_code, 0) << make.err;
  EXPECT_EQ(make.out, "linted\n");
  // ninja lints again once the included file changes.
  write_file(dir_ + "/build.ninja",
             "rule lint\n  command = " + kCli +
                 " lint --allow-include $in -MD -MF $out.d -MT $out && touch $out\n"
                 "  depfile = $out.d\n  deps = gcc\n"
                 "build lit.stamp: lint lit.frag\n");
  ASSERT_EQ(run_command({"ninja"}, dir_).exit_code, 0);
  EXPECT_NE(run_command({"ninja", "-n"}, dir_).out.find("no work to do"), std::string::npos);
  std::filesystem::last_write_time(
      dir_ + "/my chunks/lambert #1$.glsl",
      std::filesystem::last_write_time(dir_ + "/lit.stamp") + std::chrono::seconds(5));
  EXPECT_EQ(run_command({"ninja", "-n"}, dir_).out.find("no work to do"), std::string::npos);
}

TEST_F(LintDepfile, NoRulesAreWrittenAfterAnInputError) {
  const auto run =
      run_cli({"lint", "--allow-include", "lit.frag", "absent.frag", "-M", "-MF", "deps.d"}, dir_);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("absent.frag"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/deps.d"));
}

TEST_F(LintDepfile, MDWithoutMFAndMBesideADocumentAreRefused) {
  const auto md = run_cli({"lint", "lit.frag", "-MD"}, dir_);
  EXPECT_EQ(md.exit_code, 2);
  EXPECT_NE(md.err.find("lint -MD needs -MF FILE"), std::string::npos) << md.err;
  const auto json = run_cli({"lint", "lit.frag", "-M", "--format", "json"}, dir_);
  EXPECT_EQ(json.exit_code, 2);
  EXPECT_NE(json.err.find("give -MF FILE"), std::string::npos) << json.err;
  EXPECT_EQ(json.out, "");
}

}  // namespace
}  // namespace shadecheck::test
