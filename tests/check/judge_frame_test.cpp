// judge_frame on frames made from the reference itself: a frame the reference agrees with passes,
// and one whose bounds overflow the declared precision is "unbounded", not a pass.
#include <gtest/gtest.h>

#include "reference_frame.h"

namespace shadecheck::check {
namespace {

using testing::frame_of;
using testing::plan_of;
using testing::softpipe_info;

TEST(JudgeFrame, TheReferencesOwnFramePasses) {
  const ProgramPlan plan = plan_of(reference::testing::lighted_cube(true));
  const auto frame = frame_of(plan, reference::softpipe_rasterizer(plan.scene.width, plan.scene.height));
  ProgramRun run;
  ReferenceBuffers buffers;
  judge_frame(plan, frame, softpipe_info(), "mediump", run, buffers);
  EXPECT_EQ(run.judgement.verdict, Verdict::Pass) << run.judgement.reason;
  EXPECT_GT(run.comparison.pixels_compared, 10000u);
  EXPECT_EQ(run.comparison.pixels.unbounded, 0u);
  EXPECT_GT(run.reference_ms, 0.0);
}

TEST(JudgeFrame, BoundsBeyondTheDeclaredRangeMakeTheRunUnbounded) {
  // A light of 1e5 lights the cube beyond mediump's guaranteed range (2^14): GLSL ES promises
  // nothing there, so the derived bound is infinite and those pixels cannot pass.
  auto c = reference::testing::lighted_cube(true);
  c.scene.light.color = glm::dvec3(1e5);
  const ProgramPlan plan = plan_of(c);
  const auto frame = frame_of(plan, reference::softpipe_rasterizer(plan.scene.width, plan.scene.height));
  ProgramRun run;
  ReferenceBuffers buffers;
  judge_frame(plan, frame, softpipe_info(), "mediump", run, buffers);
  EXPECT_EQ(run.comparison.pixels.beyond_bound, 0u);
  EXPECT_GT(run.comparison.pixels.unbounded, 10000u);
  EXPECT_EQ(run.judgement.verdict, Verdict::Unbounded) << run.judgement.reason;
  EXPECT_NE(run.judgement.reason.find("no finite derived bound"), std::string::npos) << run.judgement.reason;
}

}  // namespace
}  // namespace shadecheck::check
