// The scene reader on several lights and the terms beyond the chapter's: [[lights]], attenuation,
// the specular and emissive terms, and the bindings that name one light or a struct's parts.
#include <gtest/gtest.h>

#include "scene_test_support.h"

namespace shadecheck::scene::testing {
namespace {

using Lines = std::vector<std::string>;

constexpr std::string_view kOneLight =
    "[light]\nkind = \"directional\"\ncolor = [1.0, 1.0, 1.0]\ndirection = [0.5, 3.0, 4.0]\n";

// kValidScene with its [light] table replaced by `lights`.
std::string with_lights(std::string_view lights) { return edited(kOneLight, lights); }

constexpr std::string_view kTwoPointLights = R"([[lights]]
kind = "point"
color = [1.0, 0.9, 0.8]
position = [3.0, 3.0, 4.0]
attenuation = [1.0, 0.02, 0.01]
[[lights]]
kind = "directional"
color = [0.3, 0.3, 0.4]
direction = [-1.0, 0.5, 1.0]
)";

TEST(SceneReaderLights, ArrayOfLightsInFileOrder) {
  SceneDir dir;
  const auto scene = dir.read(with_lights(kTwoPointLights));
  ASSERT_TRUE(scene) << ::testing::PrintToString(shown(dir.diags));
  ASSERT_EQ(scene->lights.size(), 2U);
  EXPECT_EQ(scene->lights[0].kind, LightKind::Point);
  EXPECT_EQ(scene->lights[0].attenuation, glm::dvec3(1.0, 0.02, 0.01));
  EXPECT_EQ(scene->lights[1].kind, LightKind::Directional);
  EXPECT_FALSE(scene->lights[1].attenuation.has_value());
}

TEST(SceneReaderLights, OneTableOrTheOtherAndAtMostEight) {
  SceneDir dir;
  EXPECT_FALSE(dir.read(edited(kOneLight, "")));
  EXPECT_EQ(shown(dir.diags),
            Lines{"1:1 scene-missing-field missing required table [light] (or [[lights]], for one "
                  "to 8 lights)"});
  EXPECT_FALSE(dir.read(std::string(kValidScene) + std::string(kTwoPointLights)));
  EXPECT_EQ(shown(dir.diags),
            Lines{"26:1 scene-invalid-value lights: a scene has [light] or [[lights]], not both"});
  std::string nine;
  for (int i = 0; i < 9; ++i) nine += "[[lights]]\nkind = \"point\"\ncolor = [1, 1, 1]\n";
  EXPECT_FALSE(dir.read(with_lights(nine)));
  EXPECT_EQ(shown(dir.diags),
            Lines{"8:1 scene-out-of-range lights: expected 1 to 8 [[lights]] tables, got 9"});
}

TEST(SceneReaderLights, EachLightIsCheckedAtItsOwnKeys) {
  SceneDir dir;
  EXPECT_FALSE(dir.read(
      with_lights("[[lights]]\nkind = \"point\"\ncolor = [1, 1, 1]\nposition = [0, 1, 2]\n"
                  "[[lights]]\nkind = \"directional\"\ncolor = [1, 2, 1]\ndirection = [0, 0, 1]\n"
                  "attenuation = [1, 0, 0]\n")));
  EXPECT_EQ(shown(dir.diags),
            (Lines{"14:9 scene-out-of-range lights[1].color: component 1 must be in 0..1, got 2",
                   "16:15 scene-inapplicable-key lights[1].attenuation: a directional light is "
                   "not attenuated by distance"}));
}

TEST(SceneReaderLights, SpotLightNeedsItsCone) {
  SceneDir dir;
  const std::string spot =
      "[light]\nkind = \"spot\"\ncolor = [1, 1, 1]\nposition = [0, 4, 3]\n"
      "direction = [0, -4, -3]\n";
  const auto scene = dir.read(with_lights(spot + "inner_angle = 8.0\nouter_angle = 16.0\n"));
  ASSERT_TRUE(scene) << ::testing::PrintToString(shown(dir.diags));
  EXPECT_EQ(scene->lights[0].kind, LightKind::Spot);
  EXPECT_EQ(scene->lights[0].inner_degrees, 8.0);
  EXPECT_EQ(scene->lights[0].outer_degrees, 16.0);
  EXPECT_TRUE(scene->lights[0].smooth_edge);
  EXPECT_FALSE(dir.read(with_lights(spot + "inner_angle = 20.0\nouter_angle = 16.0\n")));
  EXPECT_EQ(shown(dir.diags), Lines{"13:15 scene-out-of-range light.inner_angle: must be below "
                                    "outer_angle (16) for a smooth edge, got 20"});
  EXPECT_FALSE(
      dir.read(with_lights(spot + "edge = \"hard\"\ninner_angle = 8.0\nouter_angle = 95\n")));
  EXPECT_EQ(shown(dir.diags),
            (Lines{"15:15 scene-out-of-range light.outer_angle: must be in 0..90 degrees, got 95",
                   "14:15 scene-inapplicable-key light.inner_angle: a hard edge has only the "
                   "outer angle"}));
  EXPECT_FALSE(dir.read(with_lights(spot)));
  EXPECT_EQ(shown(dir.diags),
            (Lines{"8:1 scene-missing-field missing required field 'light.outer_angle'",
                   "8:1 scene-missing-field missing required field 'light.inner_angle'"}));
}

TEST(SceneReaderLights, AttenuationCoefficients) {
  SceneDir dir;
  const std::string point = "[light]\nkind = \"point\"\ncolor = [1, 1, 1]\nposition = [0, 1, 2]\n";
  EXPECT_FALSE(dir.read(with_lights(point + "attenuation = [0, 0, 0]\n")));
  EXPECT_EQ(shown(dir.diags),
            Lines{"12:15 scene-out-of-range light.attenuation: at least one of the constant, "
                  "linear and quadratic coefficients must be above 0"});
  EXPECT_FALSE(dir.read(with_lights(point + "attenuation = [1, -0.5, 0]\n")));
  EXPECT_EQ(shown(dir.diags), Lines{"12:15 scene-out-of-range light.attenuation: coefficient 1 "
                                    "must be in 0..1e6, got -0.5"});
}

TEST(SceneReaderLights, SpecularTermsNeedASpecularModel) {
  SceneDir dir;
  const std::string material = "color = [1.0, 0.0, 0.0, 1.0]";
  EXPECT_FALSE(dir.read(edited(material, material + "\nshininess = 8.0")));
  EXPECT_EQ(shown(dir.diags),
            Lines{"8:13 scene-inapplicable-key material.shininess: the program adds no specular "
                  "term ([lighting] specular)"});
  const std::string lighting = "normal_matrix = false";
  const auto blinn =
      edited(lighting, lighting + "\nspecular = \"blinn-phong\"\nspecular_gated = false",
             edited(material, material + "\nshininess = 8.0\nemissive = [0.1, 0, 0]"));
  const auto scene = dir.read(blinn);
  ASSERT_TRUE(scene) << ::testing::PrintToString(shown(dir.diags));
  EXPECT_EQ(scene->model.specular, Specular::BlinnPhong);
  EXPECT_FALSE(scene->model.specular_gated);
  EXPECT_EQ(scene->material.shininess, 8.0);
  EXPECT_EQ(scene->material.emissive, glm::dvec3(0.1, 0.0, 0.0));
  EXPECT_FALSE(dir.read(edited("shininess = 8.0", "shininess = 1e5", blinn)));
  EXPECT_EQ(shown(dir.diags),
            Lines{"8:13 scene-out-of-range material.shininess: must be in 0..1e4, got 100000"});
  EXPECT_FALSE(dir.read(edited(lighting, lighting + "\nspecular_gated = true")));
  EXPECT_EQ(shown(dir.diags),
            Lines{"26:18 scene-inapplicable-key lighting.specular_gated: the program adds no "
                  "specular term ([lighting] specular)"});
}

TEST(SceneReaderLights, BindingsNameOneLightOrAStructsParts) {
  SceneDir dir;
  const auto scene = dir.read(with_lights(kTwoPointLights) +
                              "[bindings]\n\"u_Lights[].color\" = \"light_color\"\n"
                              "u_Light1Direction = \"light_direction[1]\"\n");
  ASSERT_TRUE(scene) << ::testing::PrintToString(shown(dir.diags));
  EXPECT_EQ(scene->bindings.at("u_Lights[].color"), "light_color");
  EXPECT_EQ(scene->bindings.at("u_Light1Direction"), "light_direction[1]");
  EXPECT_FALSE(dir.read(with_lights(kTwoPointLights) +
                        "[bindings]\nu_Light2 = \"light_color[2]\"\nu_Eye = \"eye_position[0]\"\n"
                        "\"u_Lights[x].color\" = \"light_color\"\n"));
  EXPECT_EQ(shown(dir.diags),
            (Lines{"33:9 scene-invalid-value bindings.u_Eye: 'eye_position': only a light's "
                   "semantic names one light with [i]",
                   "32:12 scene-out-of-range bindings.u_Light2: 'light_color[2]' names light 2, "
                   "and the scene has 2 lights",
                   "34:1 scene-invalid-value bindings.\"u_Lights[x].color\": not a GLSL identifier "
                   "or a uniform's part (\"u_Lights[0].color\")"}));
}

}  // namespace
}  // namespace shadecheck::scene::testing
