// The binding plan binds exactly what the program uses, from the scene, and says what is missing.
#include <gtest/gtest.h>

#include "check/plan.h"
#include "scene/scene_reader.h"
#include "validator/reflect.h"

namespace shadecheck::check {
namespace {

const std::string kShaders = std::string(SHADECHECK_SOURCE_DIR) + "/shaders/";

validator::ProgramInterface interface_of(const std::string& name, Diagnostics& diags) {
  auto vs = validator::load_source(kShaders + name + ".vert", std::nullopt, diags);
  auto fs = validator::load_source(kShaders + name + ".frag", std::nullopt, diags);
  return *validator::reflect_program(*vs, *fs, diags);
}

TEST(Plan, BindsWhatLightedCubeUses) {
  Diagnostics diags;
  const auto scene = scene::read_scene(kShaders + "LightedCube.scene.toml", diags);
  ASSERT_TRUE(scene);
  const auto plan = plan_program(*scene, interface_of("LightedCube", diags), "", "", diags);
  ASSERT_TRUE(plan) << diags.items().size();
  EXPECT_TRUE(diags.empty());
  const auto& r = plan->request;
  EXPECT_EQ(r.attributes.size(), 3u);
  EXPECT_EQ(r.uniforms.size(), 3u);  // u_MvpMatrix, u_LightColor, u_LightDirection
  const auto& dir = r.uniforms.at("u_LightDirection").values;
  const double len = std::sqrt(0.5 * 0.5 + 3.0 * 3.0 + 4.0 * 4.0);
  EXPECT_NEAR(dir[0], 0.5 / len, 1e-7);  // normalised by the host, as Listing 8.1 line 73 does
  EXPECT_EQ(r.mesh.indices.size(), 36u);
  EXPECT_NE(r.vertex_source.find("#version 100"),
            std::string::npos);  // WebGL's dialect, explicitly
}

// The default limit grows with the canvas and the mesh, and the note says what it was made for
// and how to raise it; a limit the user gives is taken as it is.
TEST(Plan, TheDrawTimeoutScalesWithTheWorkUnlessGiven) {
  runner::DrawRequest request;
  request.width = request.height = 400;
  request.mesh = scene::make_cube(1.0F, glm::vec4(1.0F));
  set_draw_timeout(request, 0.0);
  EXPECT_DOUBLE_EQ(request.timeout_seconds, 5.5);  // 5 + 3 x 0.16 Mpx + 40 x 24e-6, up to a tenth
  EXPECT_EQ(request.timeout_note,
            "the default limit for 160000 pixels and 24 vertices; raise it with --timeout SECONDS");
  request.width = request.height = 4096;
  set_draw_timeout(request, 0.0);
  EXPECT_DOUBLE_EQ(request.timeout_seconds, 55.4);  // 5 + 3 x 16.78 Mpx
  EXPECT_EQ(
      request.timeout_note,
      "the default limit for 16.8 million pixels and 24 vertices; raise it with --timeout SECONDS");
  set_draw_timeout(request, 2.5);
  EXPECT_EQ(request.timeout_seconds, 2.5);
  EXPECT_EQ(request.timeout_note, "the limit --timeout set; raise it with --timeout SECONDS");
}

TEST(Plan, AUniformTheSceneCannotSupplyIsAnErrorNamingIt) {
  Diagnostics diags;
  auto scene = scene::read_scene(kShaders + "LightedCube_ambient.scene.toml", diags);
  ASSERT_TRUE(scene);
  scene->ambient.reset();
  EXPECT_FALSE(plan_program(*scene, interface_of("LightedCube_ambient", diags), "", "", diags));
  ASSERT_FALSE(diags.empty());
  EXPECT_EQ(diags.items()[0].rule, "bind-missing");
  EXPECT_NE(diags.items()[0].message.find("u_AmbientLight"), std::string::npos);
}

TEST(Plan, ASceneValueTheProgramIgnoresIsAWarning) {
  Diagnostics diags;
  auto scene = scene::read_scene(kShaders + "LightedCube.scene.toml", diags);
  ASSERT_TRUE(scene);
  scene->ambient = glm::dvec3(0.2);
  EXPECT_TRUE(plan_program(*scene, interface_of("LightedCube", diags), "", "", diags));
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].severity, Severity::Warning);
  EXPECT_EQ(diags.items()[0].rule, "bind-unused");
}

validator::ProgramInterface example_interface(const std::string& name, Diagnostics& diags) {
  auto vs = validator::load_source(kShaders + "examples/" + name + ".vert", std::nullopt, diags);
  auto fs = validator::load_source(kShaders + "examples/" + name + ".frag", std::nullopt, diags);
  return *validator::reflect_program(*vs, *fs, diags);
}

// An array of structs bound by pattern: element i's parts are light i's, as the host uploads
// them.
TEST(Plan, BindsAnArrayOfLightStructsElementByElement) {
  Diagnostics diags;
  const auto scene = scene::read_scene(kShaders + "examples/BlinnPhongTwoLights.scene.toml", diags);
  ASSERT_TRUE(scene);
  const auto plan =
      plan_program(*scene, example_interface("BlinnPhongTwoLights", diags), "", "", diags);
  ASSERT_TRUE(plan) << (diags.empty() ? "" : diags.items()[0].message);
  const auto& u = plan->request.uniforms;
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string light = "u_Lights[" + std::to_string(i) + "]";
    EXPECT_EQ(u.at(light + ".position").values,
              (std::vector<float>{static_cast<float>(scene->lights[i].position.x),
                                  static_cast<float>(scene->lights[i].position.y),
                                  static_cast<float>(scene->lights[i].position.z)}));
    EXPECT_EQ(u.at(light + ".attenuation").values.size(), 3u);
  }
  EXPECT_EQ(u.at("u_Shininess").values, std::vector<float>{12.0F});
  EXPECT_EQ(u.at("u_BaseColor").values.size(), 4u);  // declared vec4
}

// A light's uniform that is not an array, in a scene of two lights, is refused with what to do.
TEST(Plan, OneUniformForSeveralLightsIsAnErrorSayingHowToBindThem) {
  Diagnostics diags;
  auto scene = scene::read_scene(kShaders + "LightedCube.scene.toml", diags);
  ASSERT_TRUE(scene);
  scene->lights.push_back(scene->lights.front());
  EXPECT_FALSE(plan_program(*scene, interface_of("LightedCube", diags), "", "", diags));
  ASSERT_FALSE(diags.empty());
  EXPECT_EQ(diags.items()[0].rule, "bind-missing");
  EXPECT_NE(diags.items()[0].message.find("bind it to one ('light_color[0]') or declare an array "
                                          "of 2"),
            std::string::npos)
      << diags.items()[0].message;
}

}  // namespace
}  // namespace shadecheck::check
