// What `shadecheck check` and the extremes study share: check::plan_program applies the scene's
// [mesh] options and uploads the normal matrix in the form the scene's host computes it
// ([lighting] normal_matrix_form).
#include <cmath>

#include <gtest/gtest.h>

#include "check/plan.h"
#include "reference/lighting.h"
#include "run_cli.h"
#include "scene/scene_reader.h"
#include "validator/reflect.h"

namespace shadecheck {
namespace {

std::string rules(const Diagnostics& diags) {
  std::string s;
  for (const auto& d : diags.items()) s += d.rule + " " + d.message + "\n";
  return s;
}

// The chapter's LightedTranslatedRotatedCube scene (it uploads u_NormalMatrix), with `extra`
// appended to its [lighting] table, which is its last but [provenance].
std::optional<scene::Scene> chapter_scene_with(const std::string& lighting_extra,
                                               Diagnostics& diags) {
  const std::string shaders = std::string(SHADECHECK_SOURCE_DIR) + "/shaders/";
  std::string text = test::read_file(shaders + "LightedTranslatedRotatedCube.scene.toml");
  const auto at = text.find("normal_matrix = true\n");
  EXPECT_NE(at, std::string::npos);
  text.insert(at + std::string("normal_matrix = true\n").size(), lighting_extra);
  const std::string dir = test::make_temp_dir();
  for (const char* f : {"LightedTranslatedRotatedCube.vert", "LightedTranslatedRotatedCube.frag"})
    test::write_file(dir + "/" + f, test::read_file(shaders + f));
  test::write_file(dir + "/t.scene.toml", text);
  return scene::read_scene(dir + "/t.scene.toml", diags);
}

std::optional<check::ProgramPlan> plan(const scene::Scene& s, Diagnostics& diags) {
  auto vs = validator::load_source(s.vertex_shader.string(), validator::Stage::Vertex, diags);
  auto fs = validator::load_source(s.fragment_shader.string(), validator::Stage::Fragment, diags);
  if (!vs || !fs) return std::nullopt;
  auto vi = validator::reflect_shader(*vs, diags);
  auto fi = validator::reflect_shader(*fs, diags);
  if (!vi || !fi) return std::nullopt;
  return check::plan_program(s, validator::combine(*vi, *fi), vs->text, fs->text, diags);
}

TEST(PlanExtras, NormalMatrixFormIsReadAndRefusedWithoutANormalMatrix) {
  Diagnostics diags;
  const auto plain = chapter_scene_with("", diags);
  ASSERT_TRUE(plain) << rules(diags);
  EXPECT_EQ(plain->model.normal_matrix_form, scene::NormalMatrixForm::InverseTranspose);
  const auto cofactor = chapter_scene_with("normal_matrix_form = \"cofactor\"\n", diags);
  ASSERT_TRUE(cofactor) << rules(diags);
  EXPECT_EQ(cofactor->model.normal_matrix_form, scene::NormalMatrixForm::Cofactor);
  Diagnostics bad;
  EXPECT_FALSE(chapter_scene_with("normal_matrix_form = \"adjugate\"\n", bad));
  EXPECT_NE(rules(bad).find(
                "lighting.normal_matrix_form: expected \"inverse-transpose\" or \"cofactor\""),
            std::string::npos)
      << rules(bad);
  // With normal_matrix = false the key has nothing to apply to.
  const std::string text = "normal_matrix_form = \"cofactor\"\n";
  const std::string shaders = std::string(SHADECHECK_SOURCE_DIR) + "/shaders/";
  std::string file = test::read_file(shaders + "LightedCube.scene.toml");
  const auto at = file.find("normal_matrix = false\n");
  ASSERT_NE(at, std::string::npos);
  file.insert(at + std::string("normal_matrix = false\n").size(), text);
  const std::string dir = test::make_temp_dir();
  test::write_file(dir + "/LightedCube.vert", "");
  test::write_file(dir + "/LightedCube.frag", "");
  test::write_file(dir + "/t.scene.toml", file);
  Diagnostics inapplicable;
  EXPECT_FALSE(scene::read_scene(dir + "/t.scene.toml", inapplicable));
  EXPECT_NE(rules(inapplicable).find("scene-inapplicable-key lighting.normal_matrix_form"),
            std::string::npos)
      << rules(inapplicable);
}

TEST(PlanExtras, PlanUploadsTheScenesNormalMatrixFormAndMesh) {
  Diagnostics diags;
  auto s = chapter_scene_with("normal_matrix_form = \"cofactor\"\n", diags);
  ASSERT_TRUE(s) << rules(diags);
  // Flattened onto a plane: no inverse transpose exists, the cofactor form does.
  scene::Transform flat;
  flat.kind = scene::Transform::Kind::Scale;
  flat.vector = {1.0, 1.0, 0.0};
  s->model_transforms.push_back(flat);
  s->mesh.normal_scale = 3.5;
  const auto p = plan(*s, diags);
  ASSERT_TRUE(p) << rules(diags);
  const auto& uploaded = p->request.uniforms.at("u_NormalMatrix").values;
  const glm::mat4 expected(reference::scaled_cofactor_normal_matrix(scene::model_matrix(*s)));
  ASSERT_EQ(uploaded.size(), 16u);
  for (int i = 0; i < 16; ++i) {
    EXPECT_TRUE(std::isfinite(uploaded[static_cast<std::size_t>(i)]));
    EXPECT_EQ(uploaded[static_cast<std::size_t>(i)], expected[i / 4][i % 4]) << i;
  }
  EXPECT_EQ(p->request.mesh.normals[0],
            glm::vec3(0.0F, 0.0F, 3.5F));  // [mesh] normal_scale applied
  EXPECT_EQ(check::scene_mesh(*s).normals[0], p->request.mesh.normals[0]);

  s->model.normal_matrix_form = scene::NormalMatrixForm::InverseTranspose;
  const auto q = plan(*s, diags);
  ASSERT_TRUE(q);
  bool nonfinite = false;
  for (float v : q->request.uniforms.at("u_NormalMatrix").values)
    nonfinite = nonfinite || !std::isfinite(v);
  EXPECT_TRUE(nonfinite);  // the chapter's form of a singular matrix: what the study's E sees
}

}  // namespace
}  // namespace shadecheck
