// The host's matrices: cuon-matrix's setTranslate/rotate order, lookAt and setPerspective.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include "scene/scene_reader.h"

namespace shadecheck::scene {
namespace {

void expect_near(const glm::dvec4& actual, const glm::dvec4& expected) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-12) << "component " << i;
}

Scene load(const std::string& name) {
  Diagnostics diags;
  const auto path =
      std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders" / (name + ".scene.toml");
  auto scene = read_scene(path, diags);
  EXPECT_TRUE(scene.has_value()) << name;
  return scene.value_or(Scene{});
}

TEST(SceneMatrices, TranslatedRotatedCubeRotatesXToYThenTranslates) {
  const glm::dmat4 model = model_matrix(load("LightedTranslatedRotatedCube"));
  expect_near(model * glm::dvec4(1, 0, 0, 0), {0, 1, 0, 0});  // rotate(90, 0, 0, 1)
  expect_near(model * glm::dvec4(0, 0, 0, 1), {0, 1, 0, 1});  // setTranslate(0, 1, 0)
  expect_near(model * glm::dvec4(1, 0, 0, 1), {0, 2, 0, 1});  // rotation first, then translation
}

TEST(SceneMatrices, AnimationRotatesByTheCheckedAngle) {
  const glm::dmat4 model = model_matrix(load("LightedCube_animation"));
  const double c = std::cos(glm::radians(45.0));
  expect_near(model * glm::dvec4(1, 0, 0, 0), {c, 0, -c, 0});  // right-handed about +y
}

TEST(SceneMatrices, ViewIsLookAt) {
  const glm::dmat4 view = view_matrix(load("LightedCube"));
  expect_near(view * glm::dvec4(3, 3, 7, 1), {0, 0, 0, 1});  // the eye goes to the origin
  expect_near(view * glm::dvec4(0, 0, 0, 1), {0, 0, -std::sqrt(67.0), 1});  // looking down -z
}

TEST(SceneMatrices, ProjectionMatchesSetPerspective) {
  const glm::dmat4 p = projection_matrix(load("LightedCube"));
  // cuon-matrix setPerspective(30, 1, 1, 100): ct = cot(15 degrees), rd = 1 / 99.
  const double ct = 1.0 / std::tan(glm::radians(15.0));
  EXPECT_NEAR(p[0][0], ct, 1e-12);
  EXPECT_NEAR(p[1][1], ct, 1e-12);
  EXPECT_NEAR(p[2][2], -101.0 / 99.0, 1e-12);
  EXPECT_NEAR(p[2][3], -1.0, 1e-12);
  EXPECT_NEAR(p[3][2], -200.0 / 99.0, 1e-12);
  EXPECT_EQ(p[3][3], 0.0);
  // GL depth: near maps to -1, far to +1.
  const glm::dvec4 at_near = p * glm::dvec4(0, 0, -1, 1);
  const glm::dvec4 at_far = p * glm::dvec4(0, 0, -100, 1);
  EXPECT_NEAR(at_near.z / at_near.w, -1.0, 1e-12);
  EXPECT_NEAR(at_far.z / at_far.w, 1.0, 1e-12);
}

TEST(SceneMatrices, UploadedLightDirectionIsNormalisedWhenTheHostDoes) {
  Scene scene = load("LightedCube");
  const glm::dvec3 uploaded = uploaded_light_direction(scene.lights.front());
  const double length = std::sqrt(0.25 + 9.0 + 16.0);
  EXPECT_NEAR(uploaded.x, 0.5 / length, 1e-15);
  EXPECT_NEAR(uploaded.y, 3.0 / length, 1e-15);
  EXPECT_NEAR(uploaded.z, 4.0 / length, 1e-15);
  scene.lights.front().normalize_direction = false;
  EXPECT_EQ(uploaded_light_direction(scene.lights.front()), glm::dvec3(0.5, 3.0, 4.0));
}

}  // namespace
}  // namespace shadecheck::scene
