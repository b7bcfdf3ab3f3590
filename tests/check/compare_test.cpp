// The verifier on literal 2x2 buffers: no GL, no files.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "check/compare.h"
#include "check/verdict.h"

namespace shadecheck::check {
namespace {

struct Fixture {
  reference::ReferenceImage exact;
  reference::ToleranceImage bounds;
  runner::FrameResult frame;

  Fixture() {
    exact.width = bounds.width = frame.width = 2;
    exact.height = bounds.height = frame.height = 2;
    exact.pixels.resize(4);
    bounds.bound.assign(4, glm::dvec4(1e-3));
    frame.rgba.assign(16, 0.0F);
    for (int i = 0; i < 4; ++i) {
      exact.pixels[static_cast<std::size_t>(i)].covered = i != 3;  // pixel (1, 1) is background
      exact.pixels[static_cast<std::size_t>(i)].rgba =
          i != 3 ? glm::dvec4(0.5, 0.25, 0.0, 1.0) : glm::dvec4(0.0);
    }
    set(0, 0, {0.5F, 0.25F, 0.0F, 1.0F});
    set(1, 0, {0.5F, 0.25F, 0.0F, 1.0F});
    set(0, 1, {0.5F, 0.25F, 0.0F, 1.0F});
    set(1, 1, {0.0F, 0.0F, 0.0F, kCoverageSentinelAlpha});
  }
  void set(int x, int y, std::array<float, 4> v) {
    for (int c = 0; c < 4; ++c)
      frame.rgba[static_cast<std::size_t>((y * 2 + x) * 4 + c)] = v[static_cast<std::size_t>(c)];
  }
  Comparison compare() const { return compare_frame(frame, exact, exact, bounds, false); }
};

TEST(CompareFrame, IdenticalImagesPass) {
  Fixture f;
  const auto c = f.compare();
  EXPECT_EQ(c.pixels_compared, 3u);
  EXPECT_EQ(c.coverage_mismatches, 0u);
  EXPECT_EQ(c.pixels.beyond_bound, 0u);
  EXPECT_EQ(c.pixels.max_abs_error(), 0.0);
  EXPECT_EQ(judge(c, std::nullopt).verdict, Verdict::Pass);
}

TEST(CompareFrame, ErrorJustInsideTheBoundPassesAndJustBeyondFails) {
  Fixture f;
  f.set(1, 0, {0.5F + 0.0009F, 0.25F, 0.0F, 1.0F});
  EXPECT_EQ(f.compare().pixels.beyond_bound, 0u);
  f.set(1, 0, {0.5F + 0.0011F, 0.25F, 0.0F, 1.0F});
  const auto c = f.compare();
  EXPECT_EQ(c.pixels.beyond_bound, 1u);
  EXPECT_EQ(c.worst.x, 1);
  EXPECT_EQ(c.worst.y, 0);
  EXPECT_EQ(c.worst.channel, 0);
  EXPECT_NEAR(c.pixels.max_abs[0], 0.0011, 1e-7);
  EXPECT_NEAR(c.pixels.max_8bit_steps, 0.0011 * 255, 1e-4);
  const auto j = judge(c, std::string("the ambient term lost"));
  EXPECT_EQ(j.verdict, Verdict::FailTolerance);
  EXPECT_NE(j.reason.find("1 of 3 pixels"), std::string::npos) << j.reason;
  EXPECT_NE(j.reason.find("the ambient term lost"), std::string::npos) << j.reason;
}

TEST(CompareFrame, CoverageComesFromTheSentinelAlpha) {
  Fixture f;
  f.set(1, 1, {0.0F, 0.0F, 0.0F, 1.0F});  // drawn where the reference has background
  f.set(0, 0, {0.0F, 0.0F, 0.0F, kCoverageSentinelAlpha});  // not drawn where it should be
  const auto c = f.compare();
  EXPECT_EQ(c.coverage_mismatches, 2u);
  EXPECT_EQ(judge(c, std::nullopt).verdict, Verdict::FailCoverage);
}

TEST(CompareFrame, NanIsAnInfiniteError) {
  Fixture f;
  f.set(0, 1, {std::nanf(""), 0.25F, 0.0F, 1.0F});
  const auto c = f.compare();
  EXPECT_EQ(c.pixels.beyond_bound, 1u);
  EXPECT_TRUE(std::isinf(c.pixels.max_abs[0]));
}

TEST(CompareFrame, MeanSignedErrorTellsDarkerFromBrighter) {
  Fixture f;
  for (auto [x, y] : {std::pair{0, 0}, {1, 0}, {0, 1}}) f.set(x, y, {0.4F, 0.25F, 0.0F, 1.0F});
  const auto c = f.compare();
  EXPECT_NEAR(c.mean_signed[0], -0.1, 1e-6);
  EXPECT_NE(judge(c, std::nullopt).reason.find("darker"), std::string::npos);
}

TEST(CompareFrame, P99IsNeverUnderstated) {
  reference::ReferenceImage exact;
  reference::ToleranceImage bounds;
  runner::FrameResult frame;
  const int n = 1000;
  exact.width = bounds.width = frame.width = n;
  exact.height = bounds.height = frame.height = 1;
  exact.pixels.resize(n);
  bounds.bound.assign(n, glm::dvec4(1.0));
  frame.rgba.assign(4 * n, 1.0F);
  for (int i = 0; i < n; ++i) {
    exact.pixels[static_cast<std::size_t>(i)].covered = true;
    exact.pixels[static_cast<std::size_t>(i)].rgba = glm::dvec4(1.0);
    frame.rgba[static_cast<std::size_t>(4 * i)] =
        1.0F + static_cast<float>(i) * 1e-4F;  // errors 0 .. 0.0999
  }
  const auto c = compare_frame(frame, exact, exact, bounds, false);
  EXPECT_GE(c.pixels.p99_abs[0], 0.0989 - 1e-6);
  EXPECT_LE(c.pixels.p99_abs[0], 0.0999 * (1 + 1.0 / 32) + 1e-6);
}

TEST(CompareFrame, AnInfiniteOrNanBoundIsNotWithinTolerance) {
  // A bound the error analysis could not make finite cannot vouch for any error, however small.
  Fixture f;
  f.bounds.bound[0] = glm::dvec4(1e-3, std::numeric_limits<double>::infinity(), 1e-3, 1e-3);
  f.bounds.bound[1] = glm::dvec4(std::nan(""));
  const auto c = f.compare();
  EXPECT_EQ(c.pixels.unbounded, 2u);
  EXPECT_EQ(c.pixels.beyond_bound, 0u);
  const auto j = judge(c, std::nullopt);
  EXPECT_EQ(j.verdict, Verdict::Unbounded);
  EXPECT_EQ(to_string(j.verdict), "unbounded");
  EXPECT_TRUE(is_failure(j.verdict));
  EXPECT_NE(j.reason.find("2 of 3 pixels have no finite derived bound"), std::string::npos)
      << j.reason;
}

TEST(CompareFrame, AnErrorBeyondAFiniteBoundOutranksUnboundedPixels) {
  Fixture f;
  f.bounds.bound[0] = glm::dvec4(std::numeric_limits<double>::infinity());
  f.set(1, 0, {0.6F, 0.25F, 0.0F, 1.0F});
  const auto c = f.compare();
  EXPECT_EQ(c.pixels.unbounded, 1u);
  EXPECT_EQ(c.pixels.beyond_bound, 1u);
  EXPECT_EQ(judge(c, std::nullopt).verdict, Verdict::FailTolerance);
}

TEST(CompareFrame, VerticesWithoutBoundsAreMeasuredNotUnbounded) {
  Fixture f;
  runner::CapturedVarying v;
  v.name = "v_Color";
  v.components = 4;
  v.values = {0.5F, 0.25F, 0.0F, 1.0F};
  f.frame.varyings.push_back(v);
  f.exact.vertices.resize(1);
  f.exact.vertices[0].color = glm::dvec4(0.5, 0.25, 0.0, 1.0);
  Comparison c = f.compare();
  EXPECT_EQ(c.vertices.count, 1u);
  EXPECT_EQ(c.vertices.unbounded, 0u);
  const std::vector<reference::VertexTolerance> infinite(
      1, {glm::dvec4(std::numeric_limits<double>::infinity()), {}, {}});
  compare_vertices(f.frame, f.exact.vertices, false, &infinite, c);
  EXPECT_EQ(c.vertices.unbounded, 1u);
  EXPECT_EQ(judge(c, std::nullopt).verdict, Verdict::Unbounded);
}

}  // namespace
}  // namespace shadecheck::check
