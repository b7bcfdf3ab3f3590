// The project's own scenes: each reads cleanly and holds the values the chapter gives.
#include <algorithm>
#include <map>

#include <gtest/gtest.h>

#include "scene/scene_reader.h"
#include "scene_test_support.h"

namespace shadecheck::scene {
namespace {

const std::filesystem::path kShaders = std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders";

Scene load(const std::string& name) {
  Diagnostics diags;
  auto scene = read_scene(kShaders / (name + ".scene.toml"), diags);
  EXPECT_TRUE(diags.empty()) << name << ": "
                             << (diags.empty() ? "" : testing::show(diags.items()[0]));
  EXPECT_TRUE(scene.has_value());
  return scene.value_or(Scene{});
}

TEST(SceneFiles, EveryProgramHasASceneAndBothShaders) {
  const std::vector<std::string> expected{"LightedCube",
                                          "LightedCube_ambient",
                                          "LightedCube_animation",
                                          "LightedTranslatedRotatedCube",
                                          "PointLightedCube",
                                          "PointLightedCube_animation",
                                          "PointLightedCube_perFragment",
                                          "PointLightedSphere",
                                          "PointLightedSphere_perFragment"};
  std::vector<std::string> found;
  for (const auto& path : find_scene_files(kShaders)) {
    const Scene scene =
        load(path.filename().string().substr(0, path.filename().string().find('.')));
    found.push_back(scene.name);
    EXPECT_TRUE(std::filesystem::is_regular_file(scene.vertex_shader)) << scene.vertex_shader;
    EXPECT_TRUE(std::filesystem::is_regular_file(scene.fragment_shader)) << scene.fragment_shader;
    EXPECT_EQ(scene.vertex_shader.filename(), scene.name + ".vert");
    EXPECT_EQ(scene.fragment_shader.filename(), scene.name + ".frag");
    EXPECT_EQ(scene.width, 400);
    EXPECT_EQ(scene.height, 400);
    EXPECT_EQ(scene.clear_color, glm::dvec4(0.0, 0.0, 0.0, 1.0));
    EXPECT_EQ(scene.bindings, chapter_bindings()) << scene.name;
    EXPECT_FALSE(scene.provenance.empty()) << scene.name;
  }
  EXPECT_EQ(found, expected);  // sorted by file name
}

TEST(SceneFiles, LightedCubeHasListing81Values) {
  const Scene scene = load("LightedCube");
  EXPECT_EQ(scene.geometry.shape, Shape::Cube);
  EXPECT_EQ(scene.geometry.half_size, 1.0);
  EXPECT_EQ(scene.lights.front().kind, LightKind::Directional);
  EXPECT_EQ(scene.lights.front().color, glm::dvec3(1.0));
  EXPECT_EQ(scene.lights.front().direction, glm::dvec3(0.5, 3.0, 4.0));
  EXPECT_TRUE(scene.lights.front().normalize_direction);
  EXPECT_FALSE(scene.ambient.has_value());
  EXPECT_EQ(scene.camera.eye, glm::dvec3(3.0, 3.0, 7.0));
  EXPECT_EQ(scene.camera.fovy_degrees, 30.0);
  EXPECT_EQ(scene.camera.near, 1.0);
  EXPECT_EQ(scene.camera.far, 100.0);
  EXPECT_EQ(scene.base_color, glm::dvec4(1.0, 0.0, 0.0, 1.0));
  EXPECT_EQ(scene.base_color_source, BaseColorSource::Attribute);
  EXPECT_EQ(scene.model.evaluation, Evaluation::PerVertex);
  EXPECT_FALSE(scene.model.uses_normal_matrix);
  EXPECT_TRUE(scene.model_transforms.empty());
  EXPECT_FALSE(scene.animation.has_value());
  EXPECT_EQ(scene.provenance.at("light.direction"), "chapter: Listing 8.1 line 72");
}

TEST(SceneFiles, LightedCubeAmbientAddsListing82Ambient) {
  const Scene scene = load("LightedCube_ambient");
  ASSERT_TRUE(scene.ambient.has_value());
  EXPECT_EQ(*scene.ambient, glm::dvec3(0.2));
}

TEST(SceneFiles, LightedCubeAnimationChecksAChosenAngle) {
  const Scene scene = load("LightedCube_animation");
  ASSERT_TRUE(scene.animation.has_value());
  EXPECT_EQ(scene.animation->axis, glm::dvec3(0.0, 1.0, 0.0));
  EXPECT_EQ(scene.animation->degrees_per_second, 30.0);
  EXPECT_EQ(scene.animation->angle_degrees, 45.0);
  EXPECT_TRUE(scene.model.uses_normal_matrix);
  EXPECT_FALSE(scene.ambient.has_value());
  EXPECT_TRUE(scene.provenance.at("animation.angle").starts_with("chosen: "));
}

TEST(SceneFiles, LightedTranslatedRotatedCubeFollowsListing83Code) {
  const Scene scene = load("LightedTranslatedRotatedCube");
  ASSERT_EQ(scene.model_transforms.size(), 2u);
  EXPECT_EQ(scene.model_transforms[0].kind, Transform::Kind::Translate);
  EXPECT_EQ(scene.model_transforms[0].vector, glm::dvec3(0.0, 1.0, 0.0));  // not the prose's 0.9
  EXPECT_EQ(scene.model_transforms[1].kind, Transform::Kind::Rotate);
  EXPECT_EQ(scene.model_transforms[1].angle_degrees, 90.0);
  EXPECT_EQ(scene.model_transforms[1].vector, glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_EQ(scene.camera.eye, glm::dvec3(-7.0, 2.5, 6.0));
  EXPECT_TRUE(scene.model.uses_normal_matrix);
}

TEST(SceneFiles, PointLightedCubeUsesTheListingsLightPosition) {
  const Scene scene = load("PointLightedCube");
  EXPECT_EQ(scene.lights.front().kind, LightKind::Point);
  EXPECT_EQ(scene.lights.front().position,
            glm::dvec3(0.0, 3.0, 4.0));  // the sample's is (2.3, 4.0, 3.5)
  EXPECT_EQ(scene.geometry.half_size, 2.0);
  EXPECT_EQ(scene.camera.eye, glm::dvec3(6.0, 6.0, 14.0));
  ASSERT_EQ(scene.model_transforms.size(), 1u);
  EXPECT_EQ(scene.model_transforms[0].vector, glm::dvec3(0.0, 1.0, 0.0));
  EXPECT_NE(scene.provenance.at("light.position").find("(2.3, 4.0, 3.5)"), std::string::npos);
}

TEST(SceneFiles, PerFragmentVariantsSayPerFragment) {
  EXPECT_EQ(load("PointLightedCube_perFragment").model.evaluation, Evaluation::PerFragment);
  EXPECT_EQ(load("PointLightedSphere_perFragment").model.evaluation, Evaluation::PerFragment);
  EXPECT_EQ(load("PointLightedSphere").model.evaluation, Evaluation::PerVertex);
}

TEST(SceneFiles, PointLightedSphereHasTheSamplesValues) {
  const Scene scene = load("PointLightedSphere");
  EXPECT_EQ(scene.geometry.shape, Shape::Sphere);
  EXPECT_EQ(scene.geometry.divisions, 13);
  EXPECT_EQ(scene.base_color, glm::dvec4(1.0));
  EXPECT_EQ(scene.base_color_source, BaseColorSource::Shader);
  EXPECT_EQ(scene.lights.front().color, glm::dvec3(0.8));
  EXPECT_EQ(scene.lights.front().position, glm::dvec3(5.0, 8.0, 7.0));
  EXPECT_EQ(scene.camera.eye, glm::dvec3(0.0, 0.0, 6.0));
}

TEST(SceneFiles, FindSceneFilesSortsAndSkipsOtherFiles) {
  testing::SceneDir dir;
  dir.write("b.scene.toml", "");
  dir.write("a.scene.toml", "");
  dir.write("notes.toml", "");
  std::filesystem::create_directories(dir.path() / "sub");
  dir.write("sub/c.scene.toml", "");
  const auto files = find_scene_files(dir.path());
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), "a.scene.toml");
  EXPECT_EQ(files[1].filename(), "b.scene.toml");
  EXPECT_TRUE(find_scene_files(dir.path() / "missing").empty());
}

}  // namespace
}  // namespace shadecheck::scene
