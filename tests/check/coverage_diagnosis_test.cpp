// A coverage failure says how much and where: one pixel on an edge, a missing face, a shifted
// silhouette; frames made from the reference, then changed the way a broken program would.
#include <gtest/gtest.h>

#include "reference_frame.h"

namespace shadecheck::check {
namespace {

using testing::frame_of;
using testing::plan_of;
using testing::softpipe_info;

struct Judged {
  ProgramRun run;
  std::string reason() const { return run.judgement.reason; }
};

Judged judged(const ProgramPlan& plan, const runner::FrameResult& frame) {
  Judged j;
  ReferenceBuffers buffers;
  judge_frame(plan, frame, softpipe_info(), "mediump", j.run, buffers);
  return j;
}

bool drawn(const runner::FrameResult& f, std::size_t p) {
  return f.rgba[p * 4 + 3] != kCoverageSentinelAlpha;
}

class CoverageDiagnosis : public ::testing::Test {
 protected:
  ProgramPlan plan = plan_of(reference::testing::lighted_cube(false));
  reference::RasterizerOptions raster =
      reference::softpipe_rasterizer(plan.scene.width, plan.scene.height);
  runner::FrameResult frame = frame_of(plan, raster);
  std::size_t width() const { return static_cast<std::size_t>(frame.width); }
};

TEST_F(CoverageDiagnosis, OnePixelOnTheEdgeIsSaidToBeOnTheEdge) {
  // The leftmost drawn pixel of the middle row: on the silhouette, and (the band being a few
  // pixels of the frame) almost surely outside the band; the test asserts the verdict either way.
  const std::size_t row = static_cast<std::size_t>(frame.height / 2) * width();
  std::size_t p = row;
  while (p < row + width() && !drawn(frame, p)) ++p;
  ASSERT_LT(p, row + width());
  frame.rgba[p * 4 + 3] = kCoverageSentinelAlpha;
  const Judged j = judged(plan, frame);
  ASSERT_EQ(j.run.judgement.verdict, Verdict::FailCoverage) << j.reason();
  EXPECT_NE(j.reason().find("1 pixel is covered"), std::string::npos) << j.reason();
  EXPECT_NE(j.reason().find("one pixel on the silhouette's edge, at (" +
                            std::to_string(p % width()) + ", " + std::to_string(p / width()) + ")"),
            std::string::npos)
      << j.reason();
  EXPECT_EQ(j.reason().find("not the scene's"), std::string::npos) << j.reason();
}

TEST_F(CoverageDiagnosis, AMissingFaceIsNamedByItsTriangles) {
  // Every pixel the reference gives to the front face's triangles left empty.
  reference::FrameReference reference;
  reference::FrameSetup setup;
  setup.raster = raster;
  reference.prepare(plan.scene, plan.request.mesh, reference::host_matrices(plan.scene), setup);
  const std::uint32_t face =
      reference
          .triangles()[static_cast<std::size_t>(
              reference.winner(static_cast<std::size_t>(frame.height / 2) * width() + width() / 2))]
          .source;
  std::size_t emptied = 0;
  for (std::size_t p = 0; p < frame.rgba.size() / 4; ++p) {
    const std::int32_t w = reference.winner(p);
    if (w >= 0 && reference.triangles()[static_cast<std::size_t>(w)].source == face) {
      frame.rgba[p * 4 + 3] = kCoverageSentinelAlpha;
      ++emptied;
    }
  }
  ASSERT_GT(emptied, 100u);
  const Judged j = judged(plan, frame);
  ASSERT_EQ(j.run.judgement.verdict, Verdict::FailCoverage) << j.reason();
  EXPECT_NE(j.reason().find("triangle " + std::to_string(face) +
                            " of the mesh (in index order) is missing"),
            std::string::npos)
      << j.reason();
}

TEST_F(CoverageDiagnosis, AShiftedSilhouetteIsSaidToBeShifted) {
  // The whole image two pixels to the right.
  runner::FrameResult shifted = frame;
  for (std::size_t y = 0; y < static_cast<std::size_t>(frame.height); ++y)
    for (std::size_t x = 0; x < width(); ++x)
      for (std::size_t c = 0; c < 4; ++c)
        shifted.rgba[(y * width() + x) * 4 + c] = x >= 2 ? frame.rgba[(y * width() + x - 2) * 4 + c]
                                                         : (c == 3 ? kCoverageSentinelAlpha : 0.0F);
  const Judged j = judged(plan, shifted);
  ASSERT_EQ(j.run.judgement.verdict, Verdict::FailCoverage) << j.reason();
  EXPECT_NE(j.reason().find("its centre is shifted by (+2.00, +0.00) pixels"), std::string::npos)
      << j.reason();
  EXPECT_EQ(j.reason().find("times the scene's wide"), std::string::npos) << j.reason();
}

TEST_F(CoverageDiagnosis, NothingDrawnIsSaidPlainly) {
  for (std::size_t p = 0; p < frame.rgba.size() / 4; ++p)
    frame.rgba[p * 4 + 3] = kCoverageSentinelAlpha;
  const Judged j = judged(plan, frame);
  ASSERT_EQ(j.run.judgement.verdict, Verdict::FailCoverage) << j.reason();
  EXPECT_NE(j.reason().find("the backend drew nothing, where the reference covers"),
            std::string::npos)
      << j.reason();
}

}  // namespace
}  // namespace shadecheck::check
