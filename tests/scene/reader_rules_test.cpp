// The scene reader on structure: unknown keys, shaders, lights, model steps, the view, bindings,
// provenance, and files that are not TOML at all.
#include <gtest/gtest.h>

#include "scene_test_support.h"

namespace shadecheck::scene {
namespace {

using testing::edited;
using testing::kValidScene;
using testing::SceneDir;
using testing::shown;
using Lines = std::vector<std::string>;

std::string with(std::string_view tail) { return std::string(kValidScene) + std::string(tail); }

TEST(SceneReaderRules, UnknownKeySuggestsTheClosest) {
  SceneDir dir;
  EXPECT_FALSE(dir.read(edited("color = [1.0, 1.0, 1.0]", "colour = [1.0, 1.0, 1.0]")));
  EXPECT_EQ(shown(dir.diags),
            (Lines{"10:1 scene-unknown-key light.colour: unknown key (did you mean 'color'?)",
                   "8:1 scene-missing-field missing required field 'light.color'"}));
  dir.read(edited("width = 400", "width = 400\nborder = 1"));
  EXPECT_EQ(shown(dir.diags), Lines{"22:1 scene-unknown-key canvas.border: unknown key (known "
                                    "keys: width, height, clear_color, nothing_drawn)"});
}

TEST(SceneReaderRules, UnknownTableSuggestsTheClosest) {
  SceneDir dir;
  EXPECT_FALSE(dir.read(edited("[lighting]", "[lightning]")));
  EXPECT_EQ(shown(dir.diags),
            (Lines{"23:2 scene-unknown-key lightning: unknown key (did you mean 'lighting'?)",
                   "1:1 scene-missing-field missing required table [lighting]"}));
}

TEST(SceneReaderRules, ShaderMustExistBesideTheScene) {
  SceneDir dir;
  EXPECT_FALSE(dir.read(edited("vertex = \"a.vert\"", "vertex = \"missing.vert\"")));
  EXPECT_EQ(shown(dir.diags),
            Lines{"2:10 scene-shader-not-found program.vertex: shader file 'missing.vert' not "
                  "found (looked for " +
                  (dir.path() / "missing.vert").string() + ")"});
}

TEST(SceneReaderRules, PointLightNeedsPosition) {
  SceneDir dir;
  EXPECT_FALSE(dir.read(edited("kind = \"directional\"", "kind = \"point\"")));
  EXPECT_EQ(shown(dir.diags), (Lines{"11:13 scene-inapplicable-key light.direction: a point light "
                                     "has no fixed direction (use position)",
                                     "8:1 scene-missing-field missing required field "
                                     "'light.position' (a point light needs a position)"}));
  const auto scene = dir.read(
      edited("kind = \"directional\"\ncolor = [1.0, 1.0, 1.0]\ndirection = [0.5, 3.0, 4.0]",
             "kind = \"point\"\ncolor = [1.0, 1.0, 1.0]\nposition = [0.0, 3.0, 4.0]"));
  ASSERT_TRUE(scene);
  EXPECT_EQ(scene->lights.front().kind, LightKind::Point);
  EXPECT_EQ(scene->lights.front().position, glm::dvec3(0.0, 3.0, 4.0));
}

TEST(SceneReaderRules, DirectionalLightNeedsANonZeroDirection) {
  SceneDir dir;
  dir.read(edited("direction = [0.5, 3.0, 4.0]\n", ""));
  EXPECT_EQ(shown(dir.diags),
            Lines{"8:1 scene-missing-field missing required field 'light.direction' "
                  "(a directional light needs a direction)"});
  dir.read(edited("direction = [0.5, 3.0, 4.0]", "direction = [0, 0.0, 0]"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"11:13 scene-zero-length light.direction: must not be zero length"});
}

TEST(SceneReaderRules, EnumsAndInapplicableKeys) {
  SceneDir dir;
  dir.read(edited("shape = \"cube\"", "shape = \"cylinder\""));
  EXPECT_EQ(shown(dir.diags), Lines{"5:9 scene-invalid-value geometry.shape: expected \"cube\", "
                                    "\"sphere\" or \"mesh\", got \"cylinder\""});
  dir.read(edited("shape = \"cube\"", "shape = \"cube\"\ndivisions = 13"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"6:13 scene-inapplicable-key geometry.divisions: only a sphere has divisions"});
}

TEST(SceneReaderRules, ModelStepsInOrder) {
  SceneDir dir;
  const auto scene =
      dir.read(with("[model]\nsteps = [\n  { translate = [0, 1, 0] },\n"
                    "  { rotate = 90, axis = [0, 0, 1] },\n  { scale = [1, 2, 1] },\n]\n"));
  ASSERT_TRUE(scene);
  ASSERT_EQ(scene->model_transforms.size(), 3u);
  EXPECT_EQ(scene->model_transforms[0].kind, Transform::Kind::Translate);
  EXPECT_EQ(scene->model_transforms[1].angle_degrees, 90.0);
  EXPECT_EQ(scene->model_transforms[2].vector, glm::dvec3(1.0, 2.0, 1.0));
  // The same steps as an array of tables.
  const auto tables =
      dir.read(with("[[model.steps]]\ntranslate = [0, 1, 0]\n[[model.steps]]\nrotate = 90\n"
                    "axis = [0, 0, 1]\n"));
  ASSERT_TRUE(tables) << (dir.diags.empty() ? "" : testing::show(dir.diags.items()[0]));
  ASSERT_EQ(tables->model_transforms.size(), 2u);
  EXPECT_EQ(tables->model_transforms[1].kind, Transform::Kind::Rotate);
}

TEST(SceneReaderRules, BadModelSteps) {
  SceneDir dir;
  dir.read(with(
      "[model]\nsteps = [\n  { translate = [0, 1, 0], scale = [1, 1, 1] },\n  { rotate = 90 },\n"
      "  { scale = [1, 0, 1] },\n  { translate = [0, 1, 0], axis = [1, 0, 0] },\n  3,\n]\n"));
  EXPECT_EQ(
      shown(dir.diags),
      (Lines{"28:3 scene-invalid-value model.steps[0]: expected exactly one of translate, rotate, "
             "scale, got 2",
             "29:3 scene-missing-field missing required field 'model.steps[1].axis'",
             "30:13 scene-out-of-range model.steps[2].scale: factors must be non-zero",
             "31:35 scene-inapplicable-key model.steps[3].axis: only a rotate step has an axis",
             "32:3 scene-wrong-type model.steps[4]: expected a table, got an integer"}));
}

TEST(SceneReaderRules, DegenerateView) {
  SceneDir dir;
  dir.read(edited("center = [0.0, 0.0, 0.0]", "center = [3.0, 3.0, 7.0]"));
  EXPECT_EQ(shown(dir.diags), Lines{"14:10 scene-degenerate-view view.center: must differ from "
                                    "view.eye (no viewing direction)"});
  dir.read(edited("up = [0.0, 1.0, 0.0]", "up = [6.0, 6.0, 14.0]"));
  EXPECT_EQ(
      shown(dir.diags),
      Lines{"15:6 scene-degenerate-view view.up: must not be parallel to the viewing direction"});
}

TEST(SceneReaderRules, AnimationNeedsEveryKey) {
  SceneDir dir;
  dir.read(with("[animation]\naxis = [0, 1, 0]\ndegrees_per_second = 30\n"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"26:1 scene-missing-field missing required field 'animation.angle'"});
  const auto scene =
      dir.read(with("[animation]\naxis = [0, 1, 0]\ndegrees_per_second = 30\nangle = 45\n"));
  ASSERT_TRUE(scene && scene->animation);
  EXPECT_EQ(scene->animation->angle_degrees, 45.0);
}

TEST(SceneReaderRules, BindingsReplaceTheChaptersNames) {
  SceneDir dir;
  const auto scene = dir.read(with("[bindings]\nu_Light = \"light_color\"\n"));
  ASSERT_TRUE(scene);
  EXPECT_EQ(scene->bindings.at("u_Light"), "light_color");
  EXPECT_EQ(scene->bindings.count("u_LightColor"), 0u);
  EXPECT_EQ(scene->bindings.at("a_Position"), "position");
  dir.read(
      with("[bindings]\na_Pos = \"positon\"\nu_A = \"light_color\"\nu_B = \"light_color\"\n\"u "
           "Light\" = \"normal\"\n"));
  EXPECT_EQ(shown(dir.diags),
            (Lines{// in key order, as toml++ keeps a table
                   "27:9 scene-invalid-value bindings.a_Pos: unknown semantic 'positon' (did you "
                   "mean 'position'?)",
                   "30:1 scene-invalid-value bindings.\"u Light\": not a GLSL identifier or a "
                   "uniform's part (\"u_Lights[0].color\")",
                   "29:7 scene-duplicate-binding bindings.u_B: semantic 'light_color' is already "
                   "bound to 'u_A'"}));
}

TEST(SceneReaderRules, ProvenanceNamesFieldsAndSources) {
  SceneDir dir;
  const auto scene =
      dir.read(with("[provenance]\n\"light.color\" = \"chapter: Listing 8.1 line 70\"\n"
                    "\"model.steps[0]\" = \"chosen: why\"\n"));
  ASSERT_TRUE(scene);
  EXPECT_EQ(scene->provenance.at("light.color"), "chapter: Listing 8.1 line 70");
  dir.read(
      with("[provenance]\n\"light.colour\" = \"chapter: x\"\n\"light.color\" = \"a guess\"\n"));
  EXPECT_EQ(shown(dir.diags), (Lines{"28:17 scene-invalid-value provenance.\"light.color\": "
                                     "expected \"chapter: ...\", \"samples: ...\" or "
                                     "\"chosen: ...\", got \"a guess\"",
                                     "27:1 scene-unknown-key provenance.\"light.colour\": names no "
                                     "scene field (did you mean 'light.color'?)"}));
}

TEST(SceneReaderRules, NotTomlGetsAParseErrorWithItsLocation) {
  SceneDir dir;
  EXPECT_FALSE(dir.read("[program\nvertex = 1\n"));
  ASSERT_EQ(dir.diags.items().size(), 1u);
  const Diagnostic& d = dir.diags.items()[0];
  EXPECT_EQ(d.rule, "scene-parse");
  EXPECT_EQ(d.line, 1);
  EXPECT_EQ(d.column, 9);
  EXPECT_EQ(d.message.substr(0, 56), "not a valid TOML file: Error while parsing table header:");
  dir.read(with("[program]\n"));  // a table defined twice
  EXPECT_EQ(dir.diags.items().at(0).rule, "scene-parse");
  EXPECT_EQ(dir.diags.items().at(0).line, 26);
  dir.read(std::string("\xff\xfe\x00", 3));
  EXPECT_EQ(dir.diags.items().at(0).rule, "scene-parse");
}

TEST(SceneReaderRules, UnreadableFile) {
  SceneDir dir;
  Diagnostics diags;
  EXPECT_FALSE(read_scene(dir.path() / "absent.scene.toml", diags));
  EXPECT_EQ(shown(diags), Lines{"0:0 scene-unreadable cannot read scene file: no such file"});
  diags = Diagnostics{};
  EXPECT_FALSE(read_scene(dir.path(), diags));
  EXPECT_EQ(shown(diags), Lines{"0:0 scene-unreadable cannot read scene file: is a directory"});
}

}  // namespace
}  // namespace shadecheck::scene
