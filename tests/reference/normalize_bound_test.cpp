// The bound of normalize(): finite wherever no vector within the operand's errors is zero, even
// when those errors are a large part of its length (a sliver triangle's interpolated normal);
// infinite where the operand could be zero; and, either way, a true bound on what a stage
// computes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>

#include "chapter_scenes.h"
#include "reference/frame_reference.h"
#include "reference/tolerance.h"

namespace shadecheck::reference {
namespace {

using testing::ChapterScene;

// PointLightedSphere_perFragment with its light, ambient light and eye moved: from this eye the
// sphere's silhouette near its top has a triangle seen so nearly edge-on that the pixel centre it
// covers, (172, 322), interpolates v_Normal from planes whose coefficients reach 1e5.
ChapterScene sphere_with_a_sliver() {
  ChapterScene c = testing::point_lighted_sphere(true);
  c.scene.name = "PointLightedSphere_perFragment with a sliver";
  c.scene.lights.front().color = glm::dvec3(0.9007, 0.9932, 0.9013);
  c.scene.lights.front().position = glm::dvec3(-3.3215, 4.1866, 3.9282);
  c.scene.ambient = glm::dvec3(0.1719);
  c.scene.camera.eye = glm::dvec3(-0.6484, 0.0, 5.9649);
  c.host = testing::camera(c.scene.camera.eye);
  return c;
}

// The check's options for llvmpipe: a highp vertex stage, the mediump fragment stage in fp16.
ToleranceOptions llvmpipe_mediump() {
  ToleranceOptions o;
  o.vertex = {PrecisionModel::Fp32, DeclaredPrecision::Highp};
  o.fragment = {PrecisionModel::Fp16, DeclaredPrecision::Mediump};
  return o;
}

bool finite(const glm::dvec4& b) {
  return std::isfinite(b.r) && std::isfinite(b.g) && std::isfinite(b.b) && std::isfinite(b.a);
}

Vec3<BoundedValue> bounded(const glm::dvec3& v, const glm::dvec3& e, const ArithmeticBounds* a) {
  return {BoundedValue(v.x, e.x, a), BoundedValue(v.y, e.y, a), BoundedValue(v.z, e.z, a)};
}

TEST(NormalizeBound, EveryPixelOfTheSliverSceneHasAFiniteBound) {
  const ChapterScene c = sphere_with_a_sliver();
  EvaluationOptions exact_options = evaluation_options(PrecisionModel::Exact);
  exact_options.raster = llvmpipe_rasterizer(c.scene.width, c.scene.height);
  const ReferenceImage exact = evaluate(c.scene, c.mesh, c.host, exact_options);
  const ToleranceImage bounds = tolerance(c.scene, c.mesh, c.host, exact, llvmpipe_mediump());
  ASSERT_TRUE(exact.at(172, 322).covered);
  std::size_t covered = 0;
  for (int y = 0; y < exact.height; ++y)
    for (int x = 0; x < exact.width; ++x) {
      if (!exact.at(x, y).covered) continue;
      ++covered;
      ASSERT_TRUE(finite(bounds.at(x, y))) << "pixel (" << x << ", " << y << ")";
    }
  EXPECT_EQ(covered, 49090u);
  // Finite, and small: the planes' evaluation is bounded by how they pass through the vertices
  // (plane_setup.h), not by their coefficients' magnitudes.
  EXPECT_LT(bounds.at(172, 322).g, 0.1);

  // The check's one pass (the batched copy of the same arithmetic): the same bounds, bit for bit.
  FrameReference frame;
  FrameSetup setup;
  setup.raster = exact_options.raster;
  setup.vertex_model = PrecisionModel::Fp32;
  setup.fragment_model = PrecisionModel::Fp16;
  setup.tolerance = llvmpipe_mediump();
  frame.prepare(c.scene, c.mesh, c.host, setup);
  RowAnswers row;
  for (int y = 0; y < frame.height(); ++y) {
    frame.row(y, row);
    for (int x = 0; x < frame.width(); ++x) {
      if (row.covered()[x] == 0) continue;
      const auto at = static_cast<std::size_t>(x);
      for (std::size_t ch = 0; ch < 4; ++ch)
        ASSERT_EQ(row.bound(ch)[at], bounds.at(x, y)[static_cast<int>(ch)])
            << "pixel (" << x << ", " << y << ")";
    }
  }
}

TEST(NormalizeBound, TheSliverScenesModelledEvaluationsStayWithinTheirBounds) {
  const ChapterScene c = sphere_with_a_sliver();
  EvaluationOptions exact_options = evaluation_options(PrecisionModel::Exact);
  const ReferenceImage exact = evaluate(c.scene, c.mesh, c.host, exact_options);
  EvaluationOptions model_options = evaluation_options(PrecisionModel::Fp32);
  model_options.fragment_precision = PrecisionModel::Fp16;
  const ReferenceImage model = evaluate(c.scene, c.mesh, c.host, model_options);
  const ToleranceImage bounds = tolerance(c.scene, c.mesh, c.host, exact, llvmpipe_mediump());
  for (int y = 0; y < exact.height; ++y)
    for (int x = 0; x < exact.width; ++x) {
      const glm::dvec4 d = glm::abs(model.at(x, y).rgba - exact.at(x, y).rgba);
      for (int ch = 0; ch < 4; ++ch)
        ASSERT_LE(d[ch], bounds.at(x, y)[ch]) << "pixel (" << x << ", " << y << ")";
    }
}

TEST(NormalizeBound, AZeroNormalAtAVertexLeavesItsTrianglesUnbounded) {
  // Vertex 24 of the sliver scene's sphere, with a normal of zero length: normalize(vec3(0)) is
  // NaN in the vertex stage, and so is every fragment interpolating it.
  ChapterScene c = sphere_with_a_sliver();
  constexpr std::uint32_t kZeroed = 24;
  c.mesh.normals[kZeroed] = glm::vec3(0.0f);
  const ReferenceImage exact =
      evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Exact));
  const ToleranceImage bounds = tolerance(c.scene, c.mesh, c.host, exact, llvmpipe_mediump());
  std::size_t unbounded = 0;
  for (int y = 0; y < exact.height; ++y)
    for (int x = 0; x < exact.width; ++x) {
      const ReferencePixel& p = exact.at(x, y);
      if (!p.covered || finite(bounds.at(x, y))) continue;
      ++unbounded;
      const auto first = 3 * static_cast<std::size_t>(
                                 exact.triangles[static_cast<std::size_t>(p.triangle)].source);
      const bool touches = c.mesh.indices[first] == kZeroed ||
                           c.mesh.indices[first + 1] == kZeroed ||
                           c.mesh.indices[first + 2] == kZeroed;
      EXPECT_TRUE(touches) << "pixel (" << x << ", " << y << ")";
    }
  EXPECT_GT(unbounded, 0u);
}

TEST(NormalizeBound, AnOperandThatCouldBeZeroHasNoFiniteBound) {
  const ArithmeticBounds a = stage_arithmetic({PrecisionModel::Fp16, DeclaredPrecision::Mediump});
  auto all_infinite = [](const Vec3<BoundedValue>& n) {
    return std::isinf(n.x.error()) && std::isinf(n.y.error()) && std::isinf(n.z.error());
  };
  // Zero within the errors: every component's error reaches it.
  EXPECT_TRUE(all_infinite(normalize(bounded({0.3, -0.2, 0.1}, {0.3, 0.25, 0.1}, &a))));
  // Zero itself, exactly.
  EXPECT_TRUE(all_infinite(normalize(bounded({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, &a))));
  // Zero just outside the errors, but every vector within them so short that fp16's dot may
  // flush its square to zero.
  EXPECT_TRUE(all_infinite(normalize(bounded({0.004, 0.0, 0.0}, {0.001, 0.001, 0.001}, &a))));
  // Zero just outside the errors (y cannot reach it) and the dot far from the flush: finite.
  const Vec3<BoundedValue> n = normalize(bounded({0.3, -0.2, 0.1}, {0.3, 0.1, 0.1}, &a));
  EXPECT_TRUE(std::isfinite(n.x.error()) && std::isfinite(n.y.error()) &&
              std::isfinite(n.z.error()));
  // The sliver pixel's v_Normal: the rules operation by operation give no bound, the geometry
  // does.
  const Vec3<BoundedValue> v =
      bounded({-0.229396, 0.962593, 0.110678}, {0.111136, 0.455014, 0.0440892}, &a);
  const Vec3<BoundedValue> first_order = v * inversesqrt(dot(v, v));
  EXPECT_TRUE(std::isinf(first_order.y.error()));
  const Vec3<BoundedValue> s = normalize(v);
  EXPECT_LT(s.y.error(), 0.7);
  EXPECT_EQ(s.y.value(), first_order.y.value());
}

// Random exact vectors, perturbed by up to `spread` of their length in each component and rounded
// to the stage's format (T), normalised by the stage: how many components had a finite bound,
// how many of those the stage's result is beyond, and how many bounds are looser than the
// first-order one.
struct RandomVectors {
  int finite = 0, beyond = 0, looser = 0;
};

template <class T>
RandomVectors check_random_vectors(const ArithmeticBounds& a, double spread, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  RandomVectors out;
  for (int trial = 0; trial < 30000; ++trial) {
    const double scale = std::pow(2.0, 6.0 * unit(random));
    const glm::dvec3 v = scale * glm::dvec3(unit(random), unit(random), unit(random));
    const double reach = spread * std::fabs(unit(random)) * glm::length(v);
    T input[3];
    glm::dvec3 e;
    for (int i = 0; i < 3; ++i) {
      input[i] = to<T>(v[i] + reach * unit(random));
      e[i] = std::fabs(as_double(input[i]) - v[i]);
    }
    const Vec3<BoundedValue> operand = bounded(v, e, &a);
    const Vec3<BoundedValue> b = normalize(operand);
    const Vec3<BoundedValue> fo = operand * inversesqrt(dot(operand, operand));
    const Vec3<T> computed = normalize(Vec3<T>{input[0], input[1], input[2]});
    const glm::dvec3 n = v / glm::length(v);
    const BoundedValue* bound[3] = {&b.x, &b.y, &b.z};
    const BoundedValue* first[3] = {&fo.x, &fo.y, &fo.z};
    const double got[3] = {as_double(computed.x), as_double(computed.y), as_double(computed.z)};
    for (int i = 0; i < 3; ++i) {
      if (bound[i]->error() > first[i]->error()) ++out.looser;
      if (!std::isfinite(bound[i]->error())) continue;
      ++out.finite;
      if (!(std::fabs(got[i] - n[i]) <= bound[i]->error())) ++out.beyond;  // a NaN result too
    }
  }
  return out;
}

TEST(NormalizeBound, BoundsWhatAStageComputesFromAnyVectorWithinTheErrors) {
  const ArithmeticBounds fp16 =
      stage_arithmetic({PrecisionModel::Fp16, DeclaredPrecision::Mediump});
  const ArithmeticBounds fp32 = stage_arithmetic({PrecisionModel::Fp32, std::nullopt});
  for (const double spread : {0.9, 0.01, 0.0}) {
    SCOPED_TRACE(spread);
    const RandomVectors in_fp16 = check_random_vectors<Half>(fp16, spread, 5);
    const RandomVectors in_fp32 = check_random_vectors<float>(fp32, spread, 7);
    for (const RandomVectors& r : {in_fp16, in_fp32}) {
      EXPECT_EQ(r.beyond, 0);
      EXPECT_EQ(r.looser, 0);
      // Most bounds are finite: those that are not have zero within the errors, or overflow.
      EXPECT_GT(r.finite, 80000);
    }
  }
}

}  // namespace
}  // namespace shadecheck::reference
