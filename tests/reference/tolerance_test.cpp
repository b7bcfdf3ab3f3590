// Derived tolerances: ordered by precision, and an honest self-check: the reference's own fp32
// and fp16 evaluations stay within the bounds derived for them, at every pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "chapter_scenes.h"
#include "reference/propagation.h"
#include "reference/tolerance.h"

namespace shadecheck::reference {
namespace {

using testing::ChapterScene;

struct Excess {
  double worst_ratio = 0.0;  // max over pixels and channels of |difference| / bound
  int violations = 0;
};

// Compare `model` (evaluated with `eval`) against the exact image under `options`' bounds.
Excess check_within(const ChapterScene& c, const EvaluationOptions& eval,
                    const ToleranceOptions& options) {
  const ReferenceImage exact =
      evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Exact));
  const ReferenceImage model = evaluate(c.scene, c.mesh, c.host, eval);
  const ToleranceImage bounds = tolerance(c.scene, c.mesh, c.host, exact, options);
  Excess e;
  for (int y = 0; y < exact.height; ++y)
    for (int x = 0; x < exact.width; ++x) {
      const glm::dvec4 d = glm::abs(model.at(x, y).rgba - exact.at(x, y).rgba);
      const glm::dvec4& b = bounds.at(x, y);
      for (int ch = 0; ch < 4; ++ch) {
        if (d[ch] > b[ch]) ++e.violations;
        if (b[ch] > 0.0) e.worst_ratio = std::max(e.worst_ratio, d[ch] / b[ch]);
      }
    }
  return e;
}

EvaluationOptions stages(PrecisionModel vertex, PrecisionModel fragment) {
  EvaluationOptions o = evaluation_options(vertex);
  o.fragment_precision = fragment;
  return o;
}

ToleranceOptions tol(PrecisionModel vertex, PrecisionModel fragment) {
  ToleranceOptions o = tolerance_options(vertex);
  o.fragment.model = fragment;
  return o;
}

TEST(ReferenceTolerance, Fp16BoundsExceedFp32BoundsWhichExceedZero) {
  for (const ChapterScene& c : {testing::lighted_cube(), testing::point_lighted_sphere(true)}) {
    const ReferenceImage exact =
        evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Exact));
    const ToleranceImage t32 =
        tolerance(c.scene, c.mesh, c.host, exact, tolerance_options(PrecisionModel::Fp32));
    const ToleranceImage t16 =
        tolerance(c.scene, c.mesh, c.host, exact, tolerance_options(PrecisionModel::Fp16));
    const ToleranceImage t0 =
        tolerance(c.scene, c.mesh, c.host, exact, tolerance_options(PrecisionModel::Exact));
    EXPECT_EQ(t0.max_bound, glm::dvec4(0.0));
    ASSERT_GE(t16.worst_pixel.x, 0);
    EXPECT_TRUE(exact.at(t16.worst_pixel.x, t16.worst_pixel.y).covered);
    for (int y = 0; y < exact.height; ++y)
      for (int x = 0; x < exact.width; ++x) {
        if (!exact.at(x, y).covered) {
          EXPECT_EQ(t16.at(x, y), glm::dvec4(0.0));
          continue;
        }
        for (int ch = 0; ch < 4; ++ch) {
          ASSERT_GT(t32.at(x, y)[ch], 0.0) << c.scene.name;
          ASSERT_GT(t16.at(x, y)[ch], t32.at(x, y)[ch]) << c.scene.name;
        }
      }
    std::printf("%s: max bound fp32 %.3g, fp16 %.3g (red)\n", c.scene.name.c_str(), t32.max_bound.r,
                t16.max_bound.r);
  }
}

TEST(ReferenceTolerance, DeclaredHighpLoosensFp32ToTheSpecMinimum) {
  // Section 4.5.2's highp minimum (u = 2^-17) is 2^7 times looser than fp32 (u = 2^-24): the
  // vertex stage's arithmetic term grows by that factor, the fp32 interpolation term does not.
  const ChapterScene c = testing::lighted_cube();
  const ReferenceImage exact =
      evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Exact));
  ToleranceOptions declared = tolerance_options(PrecisionModel::Fp32);
  declared.vertex.declared = DeclaredPrecision::Highp;
  const glm::dvec2 front = testing::window_of(c, {0.0, 0.0, 1.0});
  const int x = static_cast<int>(front.x), y = static_cast<int>(front.y);
  const PixelTolerance plain = pixel_tolerance(c.scene, c.mesh, c.host, exact,
                                               tolerance_options(PrecisionModel::Fp32), x, y);
  const PixelTolerance spec = pixel_tolerance(c.scene, c.mesh, c.host, exact, declared, x, y);
  const auto vertex = static_cast<std::size_t>(ErrorSource::VertexArithmetic);
  const auto interpolation = static_cast<std::size_t>(ErrorSource::Interpolation);
  EXPECT_NEAR(spec.breakdown.by_source[vertex].r / plain.breakdown.by_source[vertex].r, 128.0, 1.0);
  EXPECT_DOUBLE_EQ(spec.breakdown.by_source[interpolation].r,
                   plain.breakdown.by_source[interpolation].r);
  EXPECT_GT(spec.bound.r, plain.bound.r);
}

TEST(ReferenceTolerance, Fp32EvaluationStaysWithinTheFp32BoundEverywhere) {
  for (const ChapterScene& c :
       {testing::lighted_cube(), testing::lighted_cube(true), testing::point_lighted_sphere(false),
        testing::point_lighted_sphere(true), testing::point_lighted_cube(false),
        testing::point_lighted_cube(true)}) {
    const Excess e = check_within(c, evaluation_options(PrecisionModel::Fp32),
                                  tolerance_options(PrecisionModel::Fp32));
    EXPECT_EQ(e.violations, 0) << c.scene.name;
    std::printf("%s fp32: worst |fp32 - exact| / bound = %.3f\n", c.scene.name.c_str(),
                e.worst_ratio);
  }
}

TEST(ReferenceTolerance, Fp16EvaluationsStayWithinTheirBoundsEverywhere) {
  for (const ChapterScene& c :
       {testing::lighted_cube(true), testing::point_lighted_sphere(false),
        testing::point_lighted_sphere(true), testing::point_lighted_cube(true)}) {
    // llvmpipe's usual split: highp vertex shader, mediump fragment shader; and fp16 throughout.
    const Excess mixed = check_within(c, stages(PrecisionModel::Fp32, PrecisionModel::Fp16),
                                      tol(PrecisionModel::Fp32, PrecisionModel::Fp16));
    const Excess all16 = check_within(c, evaluation_options(PrecisionModel::Fp16),
                                      tolerance_options(PrecisionModel::Fp16));
    EXPECT_EQ(mixed.violations, 0) << c.scene.name;
    EXPECT_EQ(all16.violations, 0) << c.scene.name;
    std::printf("%s fp16: worst ratio %.3f (fp32 vertex), %.3f (fp16 throughout)\n",
                c.scene.name.c_str(), mixed.worst_ratio, all16.worst_ratio);
  }
}

TEST(ReferenceTolerance, BreakdownNamesTheDominantTerm) {
  const ChapterScene c = testing::point_lighted_sphere(true);
  const ReferenceImage exact =
      evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Exact));
  const PixelTolerance t16 = pixel_tolerance(
      c.scene, c.mesh, c.host, exact, tol(PrecisionModel::Fp32, PrecisionModel::Fp16), 200, 200);
  EXPECT_EQ(t16.breakdown.dominant, ErrorSource::FragmentArithmetic);
  EXPECT_NE(t16.breakdown.summary.find("fragment arithmetic"), std::string::npos);
  // To first order the sources add up to the total.
  glm::dvec4 sum(0.0);
  for (const glm::dvec4& s : t16.breakdown.by_source) sum += s;
  EXPECT_NEAR(sum.r, t16.bound.r, 1e-2 * t16.bound.r);  // second-order cross terms
  const PixelTolerance t32 = pixel_tolerance(c.scene, c.mesh, c.host, exact,
                                             tolerance_options(PrecisionModel::Fp32), 200, 200);
  EXPECT_LT(t32.bound.r, t16.bound.r);
  std::printf("fp16: %s\nfp32: %s\n", t16.breakdown.summary.c_str(), t32.breakdown.summary.c_str());
}

// The batched passes read the exact evaluation's values where Propagation reads its own
// (reference/per_vertex_batch.inc's read_varyings, per_fragment_batch.inc's BoundedLanes): the
// bounds read a value only by its magnitude, so the two must be the same numbers. They are the
// same operations in double, apart from sums that start from +0, which can change only the sign
// of a zero. Held here for every vertex's varyings and the fragment stage's light uniforms.
TEST(ReferenceTolerance, BoundedValuesAreTheExactEvaluations) {
  auto same = [](double exact, double bounded) {
    return exact == bounded || (std::isnan(exact) && std::isnan(bounded));  // -0 == +0
  };
  auto expect_same3 = [&](const Vec3<double>& e, const Vec3<BoundedValue>& b, const char* what,
                          std::size_t i) {
    EXPECT_TRUE(same(e.x, b.x.value()) && same(e.y, b.y.value()) && same(e.z, b.z.value()))
        << what << " of vertex " << i;
  };
  for (const ChapterScene& c :
       {testing::lighted_cube(), testing::lighted_cube(true), testing::point_lighted_cube(false),
        testing::point_lighted_cube(true), testing::point_lighted_sphere(false),
        testing::point_lighted_sphere(true)}) {
    SCOPED_TRACE(c.scene.name);
    const ReferenceImage none;
    const detail::Propagation bounds(c.scene, c.mesh, c.host, none,
                                     tol(PrecisionModel::Fp32, PrecisionModel::Fp16),
                                     detail::SourceMask::all());
    const auto exact = detail::program<double>(c.scene, c.host, [](double x) { return x; });
    auto attribute = [](const glm::dvec4& v) { return Vec4<double>{v.x, v.y, v.z, v.w}; };
    ASSERT_EQ(bounds.varyings().size(), c.mesh.positions.size());
    for (std::size_t i = 0; i < c.mesh.positions.size(); ++i) {
      const glm::dvec4 position(glm::dvec3(c.mesh.positions[i]), 1.0),
          normal(glm::dvec3(c.mesh.normals[i]), 1.0);
      const auto e = detail::vertex_stage(exact, attribute(position), attribute(normal),
                                          attribute(detail::base_color_of(c.scene, c.mesh, i)));
      const auto& b = bounds.varyings()[i];
      expect_same3(e.world_position, b.world_position, "v_Position", i);
      expect_same3(e.normal, b.normal, "v_Normal", i);
      EXPECT_TRUE(same(e.color.x, b.color.x.value()) && same(e.color.y, b.color.y.value()) &&
                  same(e.color.z, b.color.z.value()) && same(e.color.w, b.color.w.value()))
          << "v_Color of vertex " << i;
    }
    const auto& l = bounds.fragment_program().lighting.lights.front();
    const auto& e = exact.lighting.lights.front();
    expect_same3(e.color, l.color, "u_LightColor", 0);
    expect_same3(e.direction, l.direction, "u_LightDirection", 0);
    expect_same3(e.position, l.position, "u_LightPosition", 0);
    expect_same3(exact.lighting.terms.ambient, bounds.fragment_program().lighting.terms.ambient,
                 "u_AmbientLight", 0);
  }
}

}  // namespace
}  // namespace shadecheck::reference
