// Bad input to `check`: a clear message naming the file and field, exit 2, the rest still checked.
#include <filesystem>
#include <set>
#include <string_view>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

class CheckInput : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* ext : {".vert", ".frag", ".scene.toml"}) {
      fs::copy_file(
          fs::path(SHADECHECK_SOURCE_DIR) / "shaders" / (std::string("LightedCube") + ext),
          fs::path(dir) / (std::string("LightedCube") + ext));
    }
  }
  // A second program: LightedCube's shaders under another name, its scene edited by `edit`.
  void add_broken(const std::string& name, const std::string& from, const std::string& to) {
    std::string scene = read_file(dir + "/LightedCube.scene.toml");
    const auto at = scene.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    scene.replace(at, from.size(), to);
    write_file(dir + "/" + name + ".scene.toml", scene);
  }
  CliRun check() {
    return run_cli({"check", dir, "--backend", "llvmpipe", "--json", dir + "/out.json"});
  }
  void expect_good_program_still_checked() {
    const auto j = nlohmann::json::parse(read_file(dir + "/out.json"));
    ASSERT_EQ(j["results"].size(), 1u);
    EXPECT_EQ(j["results"][0]["program"], "LightedCube");
    EXPECT_EQ(j["results"][0]["verdict"], "pass");
  }
  std::string dir = make_temp_dir();
};

TEST_F(CheckInput, TheReportListsTheInputErrorsBeforeTheResults) {
  add_broken("Broken", "fovy = 30.0\n", "");
  const auto run = run_cli({"check", dir, "--backend", "llvmpipe", "--report", dir + "/report"});
  EXPECT_EQ(run.exit_code, 2);
  const std::string index = read_file(dir + "/report/index.md");
  const auto problems = index.find("## Input diagnostics");
  ASSERT_NE(problems, std::string::npos) << index;
  const auto error = index.find("Broken.scene.toml", problems);
  EXPECT_NE(error, std::string::npos) << index;
  EXPECT_NE(index.find("projection.fovy", problems), std::string::npos) << index;
  EXPECT_LT(error, index.find("## Results"));
  EXPECT_NE(index.find("| [LightedCube]"),
            std::string::npos);  // the good program still has its row
}

TEST_F(CheckInput, MissingField) {
  add_broken("Broken", "fovy = 30.0\n", "");
  const auto run = check();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("Broken.scene.toml"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("projection.fovy"), std::string::npos) << run.err;
  expect_good_program_still_checked();
}

TEST_F(CheckInput, MistypedField) {
  add_broken("Broken", "fovy = 30.0", "fovvy = 30.0");
  const auto run = check();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("fovvy"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("fovy"), std::string::npos) << run.err;
  expect_good_program_still_checked();
}

TEST_F(CheckInput, WrongLengthVector) {
  add_broken("Broken", "color = [1.0, 1.0, 1.0]", "color = [1.0, 1.0]");
  const auto run = check();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("expected 3 numbers, got 2"), std::string::npos) << run.err;
  expect_good_program_still_checked();
}

TEST_F(CheckInput, NanInAMatrix) {
  add_broken("Broken", "steps = []", "steps = [ { translate = [nan, 0.0, 0.0] } ]");
  const auto run = check();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("Broken.scene.toml"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("model.steps"), std::string::npos) << run.err;
  expect_good_program_still_checked();
}

// One scene with a wrong value of every kind the reader knows, and one that is not TOML at all:
// each error is reported with its file, field and rule; the good program is still checked, and
// the JSON carries the errors beside its result.
TEST_F(CheckInput, ASceneWithEveryKindOfWrongValue) {
  write_file(dir + "/Wrong.scene.toml", R"(colour = 1
[program]
name = "Wrong"
vertex = "LightedCube.vert"
fragment = "missing.frag"

[geometry]
shape = "cube"
half_size = "big"
divisions = 12

[material]
color = [1.0, 0.0, 0.0, 1.5]
source = "mesh"

[light]
kind = "directional"
color = [1.0, 1.0]
direction = [0.0, 0.0, 0.0]
normalize = true

[model]
steps = [ { translate = [nan, 0.0, 0.0] }, { scale = [0.0, 1.0, 1.0] } ]

[view]
eye = [3.0, 3.0, 7.0]
center = [3.0, 3.0, 7.0]
up = [0.0, 1.0, inf]

[projection]
fovy = 180.0
near = 1.0
far = 100.0

[canvas]
width = 400.5
height = 100000

[lighting]
evaluation = "per-vertex"

[bindings]
u_A = "light_color"
u_B = "light_color"
)");
  write_file(dir + "/Unparsable.scene.toml", "[program\nname = \"x\"\n");
  const auto run = check();
  EXPECT_EQ(run.exit_code, 2);
  // Each message as "FILE:LINE:COLUMN: error: FIELD: PROBLEM [RULE]" (docs/scene-format.md).
  const std::string wrong = dir + "/Wrong.scene.toml:";
  for (const char* expected : {
           "1:1: error: colour: unknown key",
           "5:12: error: program.fragment: shader file 'missing.frag' not found",
           "9:13: error: geometry.half_size: expected a number, got a string [scene-wrong-type]",
           "10:13: error: geometry.divisions: only a sphere has divisions [scene-inapplicable-key]",
           "13:9: error: material.color: component 3 must be in 0..1, got 1.5 [scene-out-of-range]",
           "14:10: error: material.source: expected \"attribute\", \"shader\", \"uniform\" or "
           "\"texture\", got \"mesh\" [scene-invalid-value]",
           "18:9: error: light.color: expected 3 numbers, got 2 [scene-vector-length]",
           "19:13: error: light.direction: must not be zero length [scene-zero-length]",
           "error: model.steps[0].translate[0]: expected a finite number, got nan "
           "[scene-non-finite]",
           "error: model.steps[1].scale: factors must be non-zero [scene-out-of-range]",
           "error: view.up[2]: expected a finite number, got inf [scene-non-finite]",
           "error: view.center: must differ from view.eye (no viewing direction) "
           "[scene-degenerate-view]",
           "error: projection.fovy: must be in (0, 180) degrees, got 180 [scene-out-of-range]",
           "error: canvas.width: expected an integer, got a floating-point number "
           "[scene-wrong-type]",
           "error: canvas.height: must be in 1..4096, got 100000 [scene-out-of-range]",
           "error: missing required field 'lighting.normal_matrix' [scene-missing-field]",
           "error: bindings.u_B: semantic 'light_color' is already bound to 'u_A' "
           "[scene-duplicate-binding]",
       }) {
    const std::string_view text(expected);
    const std::string want =
        text.starts_with("error:") ? std::string(text) : wrong + std::string(text);
    EXPECT_NE(run.err.find(want), std::string::npos) << want << "\n" << run.err;
  }
  EXPECT_NE(run.err.find(dir + "/Unparsable.scene.toml:1:9: error: not a valid TOML file"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.err.find("internal error"), std::string::npos) << run.err;
  expect_good_program_still_checked();
  // The JSON is whole: every error of both files is in it, beside the good program's result.
  const auto j = nlohmann::json::parse(read_file(dir + "/out.json"));
  std::set<std::string> rules;
  for (const auto& d : j["diagnostics"]) rules.insert(d["rule"].get<std::string>());
  for (const char* rule :
       {"scene-parse", "scene-unknown-key", "scene-shader-not-found", "scene-wrong-type",
        "scene-inapplicable-key", "scene-out-of-range", "scene-invalid-value",
        "scene-vector-length", "scene-zero-length", "scene-non-finite", "scene-degenerate-view",
        "scene-missing-field", "scene-duplicate-binding"}) {
    EXPECT_TRUE(rules.contains(rule)) << rule << "\n" << j["diagnostics"].dump(1);
  }
  EXPECT_EQ(j["summary"]["runs"], 1);
  EXPECT_EQ(j["summary"]["input_errors"], true);
}

// An oversized shader and an oversized scene are refused before they are read (docs/limits.md),
// each with the size and the limit; the good program is still checked and the report is whole.
TEST_F(CheckInput, OversizedShaderAndScene) {
  write_file(dir + "/Huge.vert",
             read_file(dir + "/LightedCube.vert") + "//" + std::string(2 << 20, 'x') + "\n");
  add_broken("Huge", "vertex = \"LightedCube.vert\"", "vertex = \"Huge.vert\"");
  write_file(dir + "/Big.scene.toml",
             read_file(dir + "/LightedCube.scene.toml") + "#" + std::string(2 << 20, 'y') + "\n");
  const auto run = run_cli({"check", dir, "--backend", "llvmpipe", "--json", dir + "/out.json",
                            "--report", dir + "/report"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(
      run.err.find(
          "Huge.vert: error: file is 2098022 bytes, over the limit of 1048576 bytes for a shader "
          "[input]"),
      std::string::npos)
      << run.err;
  EXPECT_NE(
      run.err.find(
          "Big.scene.toml: error: scene file is 2098880 bytes, over the limit of 1048576 bytes "
          "for a scene [scene-too-large]"),
      std::string::npos)
      << run.err;
  expect_good_program_still_checked();
  EXPECT_NE(read_file(dir + "/report/index.md").find("LightedCube"), std::string::npos);
}

TEST_F(CheckInput, ShaderTheBackendRejects) {
  // glslang accepts writing both outputs; Mesa's linker refuses (GLSL ES 1.00 section 7.2).
  write_file(
      dir + "/Both.frag",
      "precision mediump float;\nvarying vec4 v_Color;\nvoid main() {\n  gl_FragColor = v_Color;\n"
      "  gl_FragData[0] = v_Color;\n}\n");
  add_broken("Both", "fragment = \"LightedCube.frag\"", "fragment = \"Both.frag\"");
  const auto run = check();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.out.find("backend-error"), std::string::npos) << run.out;
  EXPECT_NE((run.out + run.err).find("Both.frag"), std::string::npos) << run.out << run.err;
}

TEST_F(CheckInput, NotADirectory) {
  const auto run = run_cli({"check", dir + "/nope"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("not a directory of programs"), std::string::npos) << run.err;
}

TEST_F(CheckInput, UnwritableJsonLeavesNothingHalfWritten) {
  const auto run =
      run_cli({"check", dir, "--backend", "llvmpipe", "--json", dir + "/no/such/dir/out.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("[output]"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace shadecheck::test
