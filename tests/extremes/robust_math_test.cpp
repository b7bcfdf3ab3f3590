// The reference's additions for the study: the robust normalize in every number type, its error
// bound, the cofactor normal matrix, flushed inputs, and camera-relative coordinates.
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "extremes/host_change.h"
#include "reference/bounded.h"
#include "reference/evaluate.h"
#include "reference/lighting.h"
#include "reference/tolerance.h"
#include "scene/mesh.h"
#include "scene/scene_reader.h"

namespace shadecheck::reference {
namespace {

const std::string kExtremes = std::string(SHADECHECK_SOURCE_DIR) + "/shaders/extremes/";

template <class T>
double length(const Vec3<T>& v) {
  const double x = as_double(v.x), y = as_double(v.y), z = as_double(v.z);
  return std::sqrt(x * x + y * y + z * z);
}

TEST(RobustNormalize, ZeroGivesZeroInEveryModel) {
  EXPECT_EQ(length(robust_normalize(Vec3<double>{0.0, 0.0, 0.0})), 0.0);
  EXPECT_EQ(length(robust_normalize(Vec3<float>{0.0F, 0.0F, 0.0F})), 0.0);
  EXPECT_EQ(length(robust_normalize(Vec3<Half>{Half(0.0), Half(0.0), Half(0.0)})), 0.0);
  EXPECT_TRUE(
      std::isnan(length(normalize(Vec3<float>{0.0F, 0.0F, 0.0F}))));  // what the built-in does
}

TEST(RobustNormalize, HugeAndTinyVectorsKeepTheirDirectionInFp32) {
  const auto huge = robust_normalize(Vec3<float>{0.0F, 3e30F, 4e30F});
  EXPECT_NEAR(as_double(huge.y), 0.6, 1e-7);
  EXPECT_NEAR(as_double(huge.z), 0.8, 1e-7);
  EXPECT_EQ(length(normalize(Vec3<float>{0.0F, 3e30F, 4e30F})),
            0.0);  // dot overflows: inversesqrt(inf) = 0
  const auto tiny = robust_normalize(Vec3<float>{1e-40F, 0.0F, 0.0F});  // a denormal
  EXPECT_NEAR(as_double(tiny.x), 1.0, 1e-7);
}

TEST(RobustNormalize, ItsBoundIsZeroForAnExactZeroAndFiniteWhenTheBranchIsUncertain) {
  ArithmeticBounds a;
  a.unit_roundoff = 0x1p-24;
  const BoundedValue zero(0.0, 0.0, &a);
  const auto exact_zero = robust_normalize(Vec3<BoundedValue>{zero, zero, zero});
  EXPECT_EQ(exact_zero.x.value(), 0.0);
  EXPECT_EQ(exact_zero.x.error(), 0.0);
  const BoundedValue noisy(1e-9, 1e-8, &a);  // could be 0: either no direction or any direction
  const auto uncertain = robust_normalize(Vec3<BoundedValue>{noisy, zero, zero});
  EXPECT_EQ(uncertain.x.value(), 1.0);
  EXPECT_EQ(uncertain.x.error(), 2.0);
  const BoundedValue one(1.0, 1e-7, &a);
  EXPECT_LT(robust_normalize(Vec3<BoundedValue>{one, zero, zero}).x.error(),
            1e-5);  // first order: about 14 x 1e-7
}

TEST(CofactorNormalMatrix, FiniteForASingularModelAndOrientedLikeTheInverseTranspose) {
  const glm::dmat4 flat = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 1.0, 0.0));
  const glm::dmat4 c = scaled_cofactor_normal_matrix(flat);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(c[i][j]));
  EXPECT_EQ(glm::dvec3(c * glm::dvec4(0.0, 0.0, 1.0, 0.0)), glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_FALSE(std::isfinite(normal_matrix(flat)[2][2]));  // the inverse transpose has none
  const glm::dmat4 mirror = glm::rotate(glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, 2.0, 0.5)),
                                        0.7, glm::dvec3(1.0, 1.0, 0.0));
  const glm::dvec3 n(0.3, -0.4, 0.5);
  const glm::dvec3 a =
      glm::normalize(glm::dvec3(scaled_cofactor_normal_matrix(mirror) * glm::dvec4(n, 0.0)));
  const glm::dvec3 b = glm::normalize(glm::dvec3(normal_matrix(mirror) * glm::dvec4(n, 0.0)));
  EXPECT_NEAR(glm::dot(a, b), 1.0, 1e-12);
  const glm::dmat4 scaled =
      scaled_cofactor_normal_matrix(glm::scale(glm::dmat4(1.0), glm::dvec3(1e-7, 1.0, 1.0)));
  EXPECT_DOUBLE_EQ(
      std::max({std::fabs(scaled[0][0]), std::fabs(scaled[1][1]), std::fabs(scaled[2][2])}), 1.0);
}

TEST(ExtremeTolerance, AnInputBelowTheSmallestGuaranteedMagnitudeLeavesNoBound) {
  Diagnostics diags;
  // The robust variant: its normalize has a finite bound for any input its branch can decide.
  auto scene = scene::read_scene(kExtremes + "robust/normal_denormal.scene.toml", diags);
  ASSERT_TRUE(scene);
  scene::Mesh mesh = scene::make_cube(1.0F, glm::vec4(scene->base_color));
  scene::apply_mesh_options(*scene, mesh);
  const auto host = host_matrices(*scene);
  const auto image = evaluate(*scene, mesh, host, evaluation_options(PrecisionModel::Exact));
  ToleranceOptions options = tolerance_options(PrecisionModel::Fp32);
  options.vertex.declared = DeclaredPrecision::Highp;
  const auto bounds = tolerance(*scene, mesh, host, image, options);
  EXPECT_GE(bounds.max_bound.r, 1.0);  // 1e-40 may be flushed to zero: the spec bounds nothing
}

TEST(CameraRelative, TheSameImageFromSmallNumbers) {
  Diagnostics diags;
  const auto scene = scene::read_scene(kExtremes + "translate_1e7.scene.toml", diags);
  ASSERT_TRUE(scene);
  const scene::Scene moved = extremes::camera_relative(*scene);
  EXPECT_EQ(moved.camera.eye, glm::dvec3(0.0));
  EXPECT_LT(std::fabs(scene::model_matrix(moved)[3][0]),
            10.0);  // the model's translation is small now
  const scene::Mesh mesh = scene::make_cube(2.0F, glm::vec4(scene->base_color));
  const auto options = evaluation_options(PrecisionModel::Exact);
  const auto a = evaluate(*scene, mesh, options);
  const auto b = evaluate(moved, mesh, options);
  double worst = 0.0;
  std::size_t both = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (!a.at(x, y).covered || !b.at(x, y).covered) continue;
      ++both;
      worst = std::max(worst, glm::length(a.at(x, y).rgba - b.at(x, y).rgba));
    }
  EXPECT_GT(both, 5000u);
  EXPECT_LT(worst, 1e-8);
}

}  // namespace
}  // namespace shadecheck::reference
