// The diagnosis names one model, or two that the image cannot tell apart, and tries only the
// mistakes the scene's model can make.
#include <gtest/gtest.h>

#include "check/diagnosis.h"
#include "reference_frame.h"

namespace shadecheck::check {
namespace {

TEST(Diagnosis, NamesTheBestFitAlone) {
  const auto d = name_fits({{"the ambient term lost", 40}, {"the clamp at 0 dropped", 0}});
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(*d, "the clamp at 0 dropped");
}

TEST(Diagnosis, SaysSoWhenTwoFitAboutEqually) {
  const auto d = name_fits({{"the ambient term lost", 101}, {"the clamp at 0 dropped", 100}});
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(*d,
            "the clamp at 0 dropped or with the ambient term lost, which fit about equally (100 "
            "and 101 pixels "
            "beyond the bound)");
  EXPECT_FALSE(name_fits({}).has_value());
}

// A frame a point light lights from the wrong side: the directional model's "light direction
// flipped" does not apply, and none of the others explains it.
TEST(Diagnosis, APointLightGetsNoDirectionalHint) {
  auto c = reference::testing::point_lighted_cube(false);
  ProgramPlan plan = testing::plan_of(c);
  ProgramPlan mirrored = plan;
  mirrored.scene.lights.front().position = -mirrored.scene.lights.front().position;
  const auto raster = reference::softpipe_rasterizer(plan.scene.width, plan.scene.height);
  const runner::FrameResult frame = testing::frame_of(mirrored, raster);
  ProgramRun run;
  ReferenceBuffers buffers;
  judge_frame(plan, frame, testing::softpipe_info(), "mediump", run, buffers);
  ASSERT_EQ(run.judgement.verdict, Verdict::FailTolerance) << run.judgement.reason;
  EXPECT_EQ(run.judgement.reason.find("matches the model"), std::string::npos)
      << run.judgement.reason;
}

// A directional light flipped is still named.
TEST(Diagnosis, ADirectionalLightFlippedIsNamed) {
  ProgramPlan plan = testing::plan_of(reference::testing::lighted_cube(false));
  ProgramPlan flipped = plan;
  flipped.scene.lights.front().direction = -flipped.scene.lights.front().direction;
  const runner::FrameResult frame = testing::frame_of(
      flipped, reference::softpipe_rasterizer(plan.scene.width, plan.scene.height));
  ProgramRun run;
  ReferenceBuffers buffers;
  judge_frame(plan, frame, testing::softpipe_info(), "mediump", run, buffers);
  ASSERT_EQ(run.judgement.verdict, Verdict::FailTolerance) << run.judgement.reason;
  EXPECT_NE(run.judgement.reason.find("matches the model with the light direction flipped"),
            std::string::npos)
      << run.judgement.reason;
}

}  // namespace
}  // namespace shadecheck::check
