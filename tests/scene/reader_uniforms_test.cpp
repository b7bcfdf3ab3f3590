// [uniforms] entries that name a program's own uniforms: read as written, nested arrays
// flattened, booleans kept apart from numbers, and a key that is no uniform's name refused.
#include <gtest/gtest.h>

#include "scene_test_support.h"

namespace shadecheck::scene::testing {
namespace {

using Lines = std::vector<std::string>;

TEST(SceneReaderUniforms, ValuesAreKeptAsWritten) {
  SceneDir dir;
  const auto scene = dir.read(std::string(kValidScene) + R"([uniforms]
u_Exposure = 1.5
u_Mode = 2
u_Flags = [true, false]
u_Tint = [[0.5, 0.25], [1, 0]]
"u_Material.gloss" = 0.75
)");
  ASSERT_TRUE(scene) << ::testing::PrintToString(shown(dir.diags));
  const auto& v = scene->uniform_values;
  ASSERT_EQ(v.size(), 5U);
  EXPECT_EQ(v.at("u_Exposure").values, std::vector<double>{1.5});
  EXPECT_FALSE(v.at("u_Exposure").integers);
  EXPECT_TRUE(v.at("u_Mode").integers);
  EXPECT_FALSE(v.at("u_Mode").booleans);
  EXPECT_EQ(v.at("u_Flags").values, (std::vector<double>{1.0, 0.0}));
  EXPECT_TRUE(v.at("u_Flags").booleans);
  EXPECT_EQ(v.at("u_Tint").values, (std::vector<double>{0.5, 0.25, 1.0, 0.0}));
  EXPECT_EQ(v.at("u_Material.gloss").line, 31);
  EXPECT_TRUE(scene->uniform_overrides.empty());  // no light uniform was overridden
}

TEST(SceneReaderUniforms, MalformedValuesAndNamesAreRefusedAtTheirLines) {
  SceneDir dir;
  EXPECT_FALSE(dir.read(std::string(kValidScene) + R"([uniforms]
u_Name = "bright"
u_Mixed = [1.0, true]
u_Deep = [[[1.0]]]
u_Empty = []
"u_Lights[].color" = [1, 1, 1]
"2fast" = 1
light_colr = [1, 1, 1]
)"));
  EXPECT_EQ(shown(dir.diags),
            (Lines{"27:10 scene-wrong-type uniforms.u_Name: expected a number or a boolean, got a "
                   "string",
                   "28:17 scene-wrong-type uniforms.u_Mixed: mixes booleans and numbers",
                   "29:12 scene-wrong-type uniforms.u_Deep: expected a number, a boolean or an "
                   "array of them (nested at most twice, for arrays of vectors)",
                   "30:11 scene-wrong-type uniforms.u_Empty: expected a number, a boolean or an "
                   "array of them (nested at most twice, for arrays of vectors)",
                   "31:1 scene-unknown-key uniforms.\"u_Lights[].color\": not a uniform's name "
                   "(\"u_Gamma\", \"u_Material.mode\")",
                   "32:1 scene-unknown-key uniforms.2fast: not a uniform's name (\"u_Gamma\", "
                   "\"u_Material.mode\")",
                   "33:1 scene-unknown-key uniforms.light_colr: unknown key (did you mean "
                   "'light_color'?)"}));
}

}  // namespace
}  // namespace shadecheck::scene::testing
