// The scene reader on values: required fields, types, vector lengths, NaN and infinity, ranges.
// Each test edits one line of kValidScene and states every diagnostic, with its line and column.
#include <gtest/gtest.h>

#include "scene_test_support.h"

namespace shadecheck::scene {
namespace {

using testing::edited;
using testing::kValidScene;
using testing::SceneDir;
using testing::shown;
using Lines = std::vector<std::string>;

TEST(SceneReader, ValidSceneReadsWithDefaults) {
  SceneDir dir;
  const auto scene = dir.read(kValidScene);
  ASSERT_TRUE(scene.has_value()) << (dir.diags.empty() ? "" : testing::show(dir.diags.items()[0]));
  EXPECT_TRUE(dir.diags.empty());
  EXPECT_EQ(scene->name, "test");  // from test.scene.toml
  EXPECT_EQ(scene->vertex_shader, dir.path() / "a.vert");
  EXPECT_EQ(scene->geometry.half_size, 1.0);
  EXPECT_EQ(scene->base_color_source, BaseColorSource::Attribute);
  EXPECT_TRUE(scene->lights.front().normalize_direction);
  EXPECT_EQ(scene->clear_color, glm::dvec4(0.0, 0.0, 0.0, 1.0));
  EXPECT_EQ(scene->bindings, chapter_bindings());
  EXPECT_TRUE(scene->model_transforms.empty());
}

TEST(SceneReader, MissingFieldNamesIt) {
  SceneDir dir;
  EXPECT_FALSE(dir.read(edited("fragment = \"a.frag\"\n", "")));
  EXPECT_EQ(shown(dir.diags),
            Lines{"1:1 scene-missing-field missing required field 'program.fragment'"});
}

TEST(SceneReader, MissingTableNamesIt) {
  SceneDir dir;
  EXPECT_FALSE(
      dir.read(edited("[lighting]\nevaluation = \"per-vertex\"\nnormal_matrix = false\n", "")));
  EXPECT_EQ(shown(dir.diags), Lines{"1:1 scene-missing-field missing required table [lighting]"});
}

TEST(SceneReader, WrongTypes) {
  SceneDir dir;
  dir.read(edited("width = 400", "width = 400.0"));
  EXPECT_EQ(
      shown(dir.diags),
      Lines{
          "21:9 scene-wrong-type canvas.width: expected an integer, got a floating-point number"});
  dir.read(edited("shape = \"cube\"", "shape = 3"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"5:9 scene-wrong-type geometry.shape: expected a string, got an integer"});
  dir.read(edited("normal_matrix = false", "normal_matrix = 0"));
  EXPECT_EQ(
      shown(dir.diags),
      Lines{
          "25:17 scene-wrong-type lighting.normal_matrix: expected true or false, got an integer"});
  dir.read(edited("color = [1.0, 1.0, 1.0]", "color = \"white\""));
  EXPECT_EQ(
      shown(dir.diags),
      Lines{"10:9 scene-wrong-type light.color: expected an array of 3 numbers, got a string"});
  dir.read(edited("color = [1.0, 1.0, 1.0]", "color = [1.0, \"1\", 1.0]"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"10:15 scene-wrong-type light.color[1]: expected a number, got a string"});
  // A root key before the first header; the [view] table is taken out.
  dir.read("view = 3\n" +
           edited("[view]\neye = [3.0, 3.0, 7.0]\ncenter = [0.0, 0.0, 0.0]\nup = [0.0, 1.0, 0.0]\n",
                  ""));
  EXPECT_EQ(shown(dir.diags), Lines{"1:8 scene-wrong-type view: expected a table, got an integer"});
}

TEST(SceneReader, WrongVectorLength) {
  SceneDir dir;
  EXPECT_FALSE(dir.read(edited("color = [1.0, 1.0, 1.0]", "color = [1.0, 1.0]")));
  EXPECT_EQ(shown(dir.diags),
            Lines{"10:9 scene-vector-length light.color: expected 3 numbers, got 2"});
  dir.read(edited("color = [1.0, 0.0, 0.0, 1.0]", "color = [1.0, 0.0, 0.0]"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"7:9 scene-vector-length material.color: expected 4 numbers, got 3"});
}

TEST(SceneReader, NonFiniteNumbersAreRejectedEachAtItsColumn) {
  SceneDir dir;
  EXPECT_FALSE(dir.read(edited("direction = [0.5, 3.0, 4.0]", "direction = [nan, inf, -inf]")));
  EXPECT_EQ(
      shown(dir.diags),
      (Lines{"11:14 scene-non-finite light.direction[0]: expected a finite number, got nan",
             "11:19 scene-non-finite light.direction[1]: expected a finite number, got inf",
             "11:24 scene-non-finite light.direction[2]: expected a finite number, got -inf"}));
  dir.read(edited("fovy = 30.0", "fovy = nan"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"17:8 scene-non-finite projection.fovy: expected a finite number, got nan"});
}

TEST(SceneReader, CanvasSizeOutOfRange) {
  SceneDir dir;
  dir.read(edited("width = 400", "width = 0"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"21:9 scene-out-of-range canvas.width: must be in 1..4096, got 0"});
  dir.read(edited("height = 400", "height = 4097"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"22:10 scene-out-of-range canvas.height: must be in 1..4096, got 4097"});
  EXPECT_TRUE(dir.read(edited("width = 400", "width = 4096")));
}

TEST(SceneReader, SphereDivisionsOutOfRange) {
  SceneDir dir;
  const auto sphere = [](std::string_view divisions) {
    return edited("shape = \"cube\"", "shape = \"sphere\"\ndivisions = " + std::string(divisions));
  };
  dir.read(sphere("2"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"6:13 scene-out-of-range geometry.divisions: must be in 3..1024, got 2"});
  dir.read(sphere("1025"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"6:13 scene-out-of-range geometry.divisions: must be in 3..1024, got 1025"});
  dir.read(sphere("300"));
  EXPECT_EQ(shown(dir.diags), Lines{"6:13 scene-out-of-range geometry.divisions: 300 divisions "
                                    "make 90601 vertices, more than "
                                    "16-bit indices reach (at most 255 divisions)"});
  const auto ok = dir.read(sphere("255"));
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->geometry.divisions, 255);
}

TEST(SceneReader, ProjectionOutOfRange) {
  SceneDir dir;
  dir.read(edited("near = 1.0", "near = 0.0"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"18:8 scene-out-of-range projection.near: must be greater than 0, got 0"});
  dir.read(edited("far = 100.0", "far = 1.0"));
  EXPECT_EQ(shown(dir.diags), Lines{"19:7 scene-out-of-range projection.far: must be greater than "
                                    "projection.near (1), got 1"});
  dir.read(edited("fovy = 30.0", "fovy = 180"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"17:8 scene-out-of-range projection.fovy: must be in (0, 180) degrees, got 180"});
  dir.read(edited("fovy = 30.0", "fovy = 0"));
  EXPECT_EQ(dir.diags.items().at(0).rule, "scene-out-of-range");
}

TEST(SceneReader, OtherRanges) {
  SceneDir dir;
  dir.read(edited("shape = \"cube\"", "shape = \"cube\"\nhalf_size = 0"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"6:13 scene-out-of-range geometry.half_size: must be greater than 0, got 0"});
  dir.read(edited("color = [1.0, 0.0, 0.0, 1.0]", "color = [1.5, 0.0, 0.0, 1.0]"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"7:9 scene-out-of-range material.color: component 0 must be in 0..1, got 1.5"});
}

TEST(SceneReader, ReportsEveryErrorInTheFile) {
  SceneDir dir;
  std::string text = edited("width = 400", "width = 0");
  text = edited("color = [1.0, 1.0, 1.0]", "color = [1.0, 1.0]", text);
  text = edited("fragment = \"a.frag\"", "fragment = \"b.frag\"", text);
  text = edited("far = 100.0", "far = inf", text);
  EXPECT_FALSE(dir.read(text));
  const auto lines = shown(dir.diags);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].substr(0, 27), "3:12 scene-shader-not-found");
  EXPECT_EQ(lines[1], "10:9 scene-vector-length light.color: expected 3 numbers, got 2");
  EXPECT_EQ(lines[2], "19:7 scene-non-finite projection.far: expected a finite number, got inf");
  EXPECT_EQ(lines[3], "21:9 scene-out-of-range canvas.width: must be in 1..4096, got 0");
  for (const auto& d : dir.diags.items())
    EXPECT_EQ(d.file, (dir.path() / "test.scene.toml").string());
}

}  // namespace
}  // namespace shadecheck::scene
