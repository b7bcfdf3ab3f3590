// The analytic sphere: the right silhouette, the right colours, and the tessellated reference
// converging to it as divisions grow (no GL: the reference against the reference).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "reference/analytic_sphere.h"
#include "scene/mesh.h"
#include "scene/scene_reader.h"
#include "tradeoff/measure.h"

namespace shadecheck {
namespace {

scene::Scene sphere() {
  Diagnostics diags;
  auto s = scene::read_scene(
      std::string(SHADECHECK_SOURCE_DIR) + "/shaders/PointLightedSphere_perFragment.scene.toml",
      diags);
  EXPECT_TRUE(s.has_value());
  return *s;
}

TEST(AnalyticSphere, CoversTheDiscThePerspectiveProjects) {
  const auto s = sphere();
  const auto image = reference::analytic_sphere(s, reference::host_matrices(s), 400, 400);
  // A unit sphere 6 away subtends asin(1/6); its silhouette is a circle of radius
  // tan(asin(1/6)) / tan(fovy / 2) in NDC, 200 pixels per NDC unit.
  const double radius =
      std::tan(std::asin(1.0 / 6.0)) / std::tan(15.0 * std::numbers::pi / 180.0) * 200.0;
  const double area = std::numbers::pi * radius * radius;
  EXPECT_NEAR(static_cast<double>(image.covered_count()), area, area * 1e-3);
  EXPECT_TRUE(image.at(200, 200).covered);
  EXPECT_FALSE(image.at(0, 0).covered);
  EXPECT_EQ(image.at(0, 0).rgba, s.clear_color);
}

TEST(AnalyticSphere, LightsTheHitPointWithItsOwnNormal) {
  const auto s = sphere();
  const auto image = reference::analytic_sphere(s, reference::host_matrices(s), 400, 400);
  // Independently of the matrices: the eye at (0, 0, 6) looks down -z with a 30 degree field of
  // view, so the ray through pixel centre (x, y) has direction (x_ndc t, y_ndc t, -1), t = tan 15.
  // Its nearest hit on the unit sphere is lit by Equations 8.1 to 8.3 with normal = hit.
  const double t = std::tan(15.0 * std::numbers::pi / 180.0);
  for (const auto& [x, y] : {std::pair{200, 200}, std::pair{250, 290}, std::pair{120, 160}}) {
    const glm::dvec3 eye(0.0, 0.0, 6.0);
    const glm::dvec3 d = glm::normalize(
        glm::dvec3((2.0 * (x + 0.5) / 400 - 1.0) * t, (2.0 * (y + 0.5) / 400 - 1.0) * t, -1.0));
    const double b = glm::dot(eye, d), c = glm::dot(eye, eye) - 1.0;
    const glm::dvec3 hit = eye + (-b - std::sqrt(b * b - c)) * d;
    const double diffuse =
        std::max(glm::dot(glm::normalize(s.lights.front().position - hit), hit), 0.0);
    const double expected = s.lights.front().color.r * diffuse + s.ambient->r;
    ASSERT_TRUE(image.at(x, y).covered);
    EXPECT_NEAR(image.at(x, y).rgba.r, expected, 1e-9) << x << ", " << y;
    EXPECT_DOUBLE_EQ(image.at(x, y).rgba.a, 1.0);
  }
}

// The exact reference of the tessellated sphere (per-vertex: Gouraud; per-fragment: interpolated
// normals on flat facets) against the true sphere: the error must fall as the facets shrink.
TEST(AnalyticSphere, TessellatedReferencesConvergeToIt) {
  for (auto evaluation : {scene::Evaluation::PerVertex, scene::Evaluation::PerFragment}) {
    auto s = sphere();
    s.width = s.height = 200;
    s.model.evaluation = evaluation;
    const auto host = reference::host_matrices(s);
    const auto exact = reference::analytic_sphere(s, host, 200, 200);
    double last_mean = INFINITY, last_p99 = INFINITY;
    for (int divisions : {4, 8, 16, 32, 64}) {
      const auto mesh = scene::make_sphere(divisions, glm::vec4(s.base_color));
      const auto image = reference::evaluate(
          s, mesh, host, reference::evaluation_options(reference::PrecisionModel::Exact));
      runner::FrameResult frame;
      frame.width = frame.height = 200;
      for (const auto& p : image.pixels)
        for (int c = 0; c < 4; ++c)
          frame.rgba.push_back(p.covered ? static_cast<float>(p.rgba[c]) : -1.0F);
      const auto e = tradeoff::frame_error(frame, exact);
      EXPECT_LT(e.mean_abs, last_mean) << divisions;
      EXPECT_LT(e.p99_abs, last_p99) << divisions;
      last_mean = e.mean_abs;
      last_p99 = e.p99_abs;
    }
    EXPECT_LT(last_mean, tradeoff::kOneStep);
  }
}

}  // namespace
}  // namespace shadecheck
