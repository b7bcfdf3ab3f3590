// Culling is judged, not assumed: a frame drawn with front faces culled passes against a reference
// that culls them too, and fails against one that does not, since the far faces are lit otherwise.
#include <gtest/gtest.h>

#include "reference_frame.h"

namespace shadecheck::check {
namespace {

using testing::frame_of;
using testing::plan_of;
using testing::softpipe_info;

TEST(Culling, AFrameWithFrontFacesCulledFailsAgainstAReferenceThatDrawsThem) {
  ProgramPlan plan = plan_of(reference::testing::lighted_cube(true));
  auto raster = reference::softpipe_rasterizer(plan.scene.width, plan.scene.height);
  raster.cull_face = scene::CullFace::Front;
  const auto frame = frame_of(plan, raster);

  plan.scene.cull_face = scene::CullFace::Front;
  ProgramRun culled;
  ReferenceBuffers buffers;
  judge_frame(plan, frame, softpipe_info(), "mediump", culled, buffers);
  EXPECT_EQ(culled.judgement.verdict, Verdict::Pass) << culled.judgement.reason;

  plan.scene.cull_face = scene::CullFace::None;
  ProgramRun drawn;
  judge_frame(plan, frame, softpipe_info(), "mediump", drawn, buffers);
  EXPECT_NE(drawn.judgement.verdict, Verdict::Pass);
  EXPECT_GT(drawn.comparison.pixels.beyond_bound, 1000u) << drawn.judgement.reason;
  EXPECT_EQ(drawn.comparison.coverage_mismatches, 0u);  // the silhouette is the same
}

}  // namespace
}  // namespace shadecheck::check
