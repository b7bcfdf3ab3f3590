// Structured output and the ways to silence a rule.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

TEST(LintJson, CarriesTheSameDiagnostics) {
  const auto run = run_cli({"lint", "--format", "json", "tests/lint_cases/unused.bad.vert"});
  EXPECT_EQ(run.exit_code, 0);
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["diagnostics"].size(), 3u);
  const auto& d = j["diagnostics"][0];
  EXPECT_EQ(d["file"], "tests/lint_cases/unused.bad.vert");
  EXPECT_EQ(d["line"], 1);
  EXPECT_EQ(d["column"], 16);
  EXPECT_EQ(d["severity"], "warning");
  EXPECT_EQ(d["rule"], "unused-attribute");
  EXPECT_EQ(j["summary"]["warnings"], 3);
  EXPECT_EQ(j["summary"]["errors"], 0);
}

TEST(Suppression, CommandLineDisable) {
  const auto run = run_cli({"lint", "-Werror", "--disable", "unused-attribute,unused-uniform",
                            "--disable", "unused-varying", "tests/lint_cases/unused.bad.vert"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

TEST(Suppression, CommentsInTheSource) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/s.vert",
             "// shadecheck-disable unused-uniform\n"
             "attribute vec4 a_Position;\nattribute vec4 a_Normal;\nuniform vec3 u_L;\nuniform "
             "vec3 u_Spare;\n"
             "varying vec4 v_C;\nvoid main() {\n  gl_Position = a_Position;\n"
             "  // shadecheck-disable-next-line unclamped-dot\n"
             "  float d = dot(u_L, normalize(a_Normal.xyz));\n  v_C = vec4(d);\n}\n");
  const auto run = run_cli({"lint", "-Werror", dir + "/s.vert"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

TEST(Suppression, CompilerErrorsCannotBeSilenced) {
  const auto run =
      run_cli({"lint", "--disable", "glsl-compile", "shaders/errata/LightedCube_ambient.vert"});
  EXPECT_EQ(run.exit_code, 1);
}

TEST(Reflect, ProgramInterfaceSaysWhichStageUsesWhat) {
  const auto run =
      run_cli({"reflect", "--format", "json", "shaders/PointLightedCube_perFragment.vert",
               "shaders/PointLightedCube_perFragment.frag"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["programs"].size(), 1u);
  bool found = false;
  for (const auto& v : j["programs"][0]["variables"]) {
    if (v["name"] == "v_Normal") {
      found = true;
      EXPECT_EQ(v["storage"], "varying");
      EXPECT_EQ(v["type"], "vec3");
      EXPECT_EQ(v["used_in"], nlohmann::json::array({"vertex", "fragment"}));
    }
    if (v["name"] == "u_LightPosition") {
      EXPECT_EQ(v["used_in"], nlohmann::json::array({"fragment"}));
    }
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(j["shaders"][1]["uniforms"][0]["precision"],
            "mediump");  // in argument order: .vert, .frag
}

TEST(Version, NamesEveryLibrary) {
  const auto run = run_cli({"--version"});
  EXPECT_EQ(run.exit_code, 0);
  for (const char* lib : {"glslang", "SPIRV-Tools", "GLM"})
    EXPECT_NE(run.out.find(lib), std::string::npos) << lib;
}

}  // namespace
}  // namespace shadecheck::test

namespace shadecheck::test {
namespace {

// The lift renames words GLSL ES 3.10 reserves; the SPIR-V must still name them as the shader does.
TEST(Compile, ReservedWordsKeepTheirNamesInSpirv) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/s.frag",
             "precision mediump float;\nuniform float sample;\nvoid main() { gl_FragColor = "
             "vec4(sample); }\n");
  const auto run = run_cli({"compile", dir + "/s.frag", "-o", dir + "/s.spv", "--disassemble"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("OpName %sample \"sample\""), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("OpDecorate %sample RelaxedPrecision"), std::string::npos);
}

// WebGL 1.0's own example: text the preprocessor removes may hold any character.
TEST(Lint, CharactersInRemovedGroupsAreAccepted) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/pp.frag",
             "#ifdef __cplusplus\n#line 42 \"foo.glsl\"\n#endif\nprecision mediump float;\n"
             "void main() { gl_FragColor = vec4(1.0); }\n");
  const auto run = run_cli({"lint", "-Werror", dir + "/pp.frag"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

TEST(Lint, UnusedDeeplyNestedStructIsStillTooDeep) {
  const std::string dir = make_temp_dir();
  write_file(
      dir + "/n.frag",
      "precision mediump float;\nstruct A { float a; };\nstruct B { A a; };\nstruct C { B b; };\n"
      "struct D { C c; };\nstruct E { D d; };\nuniform E u_e;\nvoid main() { gl_FragColor = "
      "vec4(1.0); }\n");
  const auto run = run_cli({"lint", dir + "/n.frag"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("[webgl-struct-nesting]"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace shadecheck::test
