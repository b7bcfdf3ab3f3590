// The scene fields the extremes catalogue added: [uniforms] (NaN, infinity, colours outside
// 0..1), [mesh] normal_scale, model.singular and lighting.normalize. Every existing scene stays
// valid (tests/scene); these read what only the catalogue writes.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "run_cli.h"
#include "scene/mesh.h"
#include "scene/scene_reader.h"

namespace shadecheck::scene {
namespace {

// A directional-light scene with two empty shader files beside it, plus `extra` at the end.
std::optional<Scene> read_with(const std::string& extra, Diagnostics& diags,
                               const std::string& light = "") {
  const std::string dir = test::make_temp_dir();
  test::write_file(dir + "/a.vert", "");
  test::write_file(dir + "/a.frag", "");
  const std::string light_table =
      light.empty()
          ? "kind = \"directional\"\ncolor = [1.0, 1.0, 1.0]\ndirection = [0.0, 0.0, 1.0]\n"
          : light;
  test::write_file(
      dir + "/t.scene.toml",
      "[program]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\n[geometry]\nshape = \"cube\"\n"
      "[material]\ncolor = [1.0, 0.0, 0.0, 1.0]\n[light]\n" +
          light_table +
          "[view]\neye = [0.0, 0.0, 5.0]\ncenter = [0.0, 0.0, 0.0]\nup = [0.0, 1.0, 0.0]\n"
          "[projection]\nfovy = 30.0\nnear = 1.0\nfar = 100.0\n[canvas]\nwidth = 8\nheight = 8\n"
          "[lighting]\nevaluation = \"per-vertex\"\nnormal_matrix = true\n" +
          extra);
  return read_scene(dir + "/t.scene.toml", diags);
}

std::string rules(const Diagnostics& diags) {
  std::string s;
  for (const auto& d : diags.items()) s += d.rule + " " + d.message + "\n";
  return s;
}

TEST(SceneExtras, UniformsTakeNanInfinityAndColoursOutsideZeroToOne) {
  Diagnostics diags;
  const auto s = read_with(
      "[ambient]\ncolor = [0.2, 0.2, 0.2]\n[uniforms]\nlight_color = [nan, 4.0, -2]\n"
      "ambient_light = [inf, -inf, 0.5]\nlight_direction = [0.0, 0.0, 0.0]\n",
      diags);
  ASSERT_TRUE(s) << rules(diags);
  EXPECT_TRUE(std::isnan(s->lights.front().color.r));
  EXPECT_EQ(s->lights.front().color.g, 4.0);
  EXPECT_EQ(s->lights.front().color.b, -2.0);
  EXPECT_TRUE(std::isinf(s->ambient->r) && s->ambient->r > 0);
  EXPECT_TRUE(std::isinf(s->ambient->g) && s->ambient->g < 0);
  EXPECT_EQ(s->lights.front().direction,
            glm::dvec3(0.0));  // a zero direction, refused in [light], is allowed here
  EXPECT_EQ(s->uniform_overrides,
            (std::vector<std::string>{"light_color", "ambient_light", "light_direction"}));
}

TEST(SceneExtras, UniformsCheckTypesLengthsAndTheLightKind) {
  Diagnostics diags;
  EXPECT_FALSE(
      read_with("[uniforms]\nlight_color = [1.0, 2.0]\nlight_position = [1.0, 2.0, 3.0]\n"
                "ambient_light = [1.0, \"x\", 3.0]\nlight_colour = [1.0, 1.0, 1.0]\n",
                diags));
  const std::string text = rules(diags);
  EXPECT_NE(text.find("scene-vector-length uniforms.light_color: expected 3 numbers, got 2"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("scene-inapplicable-key uniforms.light_position"), std::string::npos) << text;
  EXPECT_NE(
      text.find("scene-wrong-type uniforms.ambient_light[1]: expected a number, got a string"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("scene-unknown-key uniforms.light_colour"), std::string::npos) << text;
}

TEST(SceneExtras, MeshNormalScaleReachesTheMeshAsFloat) {
  Diagnostics diags;
  const auto s = read_with("[mesh]\nnormal_scale = 1e-40\n", diags);
  ASSERT_TRUE(s) << rules(diags);
  EXPECT_EQ(s->mesh.normal_scale, 1e-40);
  Mesh mesh = make_cube(1.0F, glm::vec4(1.0F));
  apply_mesh_options(*s, mesh);
  EXPECT_EQ(mesh.normals[0].z, static_cast<float>(1e-40));  // an fp32 denormal, not zero
  EXPECT_GT(mesh.normals[0].z, 0.0F);
  EXPECT_LT(mesh.normals[0].z, std::numeric_limits<float>::min());
  Diagnostics bad;
  EXPECT_FALSE(
      read_with("[mesh]\nnormal_scale = nan\n", bad));  // finite only: the extremes are finite ones
  EXPECT_NE(rules(bad).find("scene-non-finite mesh.normal_scale"), std::string::npos) << rules(bad);
}

TEST(SceneExtras, MeshNormalizeNormalsIsTheHostsUnitNormals) {
  for (const char* scale : {"1e-40", "1e30", "3.5"}) {
    Diagnostics diags;
    const auto s = read_with(
        std::string("[mesh]\nnormal_scale = ") + scale + "\nnormalize_normals = true\n", diags);
    ASSERT_TRUE(s) << rules(diags);
    Mesh mesh = make_cube(1.0F, glm::vec4(1.0F));
    apply_mesh_options(*s, mesh);
    EXPECT_EQ(mesh.normals[0], glm::vec3(0.0F, 0.0F, 1.0F))
        << scale;  // scaled, then normalised in double
    EXPECT_EQ(mesh.normals[4], glm::vec3(1.0F, 0.0F, 0.0F)) << scale;
  }
  Diagnostics diags;
  const auto zero = read_with("[mesh]\nnormal_scale = 0.0\nnormalize_normals = true\n", diags);
  ASSERT_TRUE(zero) << rules(diags);
  Mesh mesh = make_cube(1.0F, glm::vec4(1.0F));
  apply_mesh_options(*zero, mesh);
  EXPECT_EQ(mesh.normals[0], glm::vec3(0.0F));  // no direction to restore
}

TEST(SceneExtras, ASingularModelNeedsItsOwnKey) {
  Diagnostics refused;
  EXPECT_FALSE(read_with("[model]\nsteps = [{ scale = [1.0, 1.0, 0.0] }]\n", refused));
  EXPECT_NE(rules(refused).find("factors must be non-zero"), std::string::npos) << rules(refused);
  Diagnostics diags;
  const auto s =
      read_with("[model]\nsingular = true\nsteps = [{ scale = [1.0, 1.0, 0.0] }]\n", diags);
  ASSERT_TRUE(s) << rules(diags);
  EXPECT_TRUE(s->allow_singular_model);
  EXPECT_EQ(model_matrix(*s)[2][2], 0.0);
}

TEST(SceneExtras, LightingNormalizeChoosesTheRobustOne) {
  Diagnostics diags;
  const auto robust = read_with("normalize = \"robust\"\n", diags);
  ASSERT_TRUE(robust) << rules(diags);
  EXPECT_TRUE(robust->model.robust_normalize);
  const auto builtin = read_with("normalize = \"builtin\"\n", diags);
  ASSERT_TRUE(builtin) << rules(diags);
  EXPECT_FALSE(builtin->model.robust_normalize);
  Diagnostics bad;
  EXPECT_FALSE(read_with("normalize = \"safe\"\n", bad));
  EXPECT_NE(
      rules(bad).find("scene-invalid-value lighting.normalize: expected \"builtin\" or \"robust\""),
      std::string::npos)
      << rules(bad);
}

}  // namespace
}  // namespace shadecheck::scene
