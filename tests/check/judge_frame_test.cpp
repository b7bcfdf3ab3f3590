// judge_frame on frames made from the reference itself: a frame the reference agrees with passes,
// and one whose bounds overflow the declared precision is "unbounded", not a pass.
#include <gtest/gtest.h>

#include "../reference/chapter_scenes.h"
#include "check/conformance.h"

namespace shadecheck::check {
namespace {

// The exact image as a backend would return it (RGBA32F, sentinel alpha where nothing is drawn)
// and the vertex outputs as transform feedback captures them.
runner::FrameResult frame_of(const ProgramPlan& plan, const reference::RasterizerOptions& raster) {
  reference::EvaluationOptions o;
  o.raster = raster;
  const auto image = reference::evaluate(plan.scene, plan.request.mesh, reference::host_matrices(plan.scene), o);
  runner::FrameResult f;
  f.width = image.width;
  f.height = image.height;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto& p = image.at(x, y);
      for (int c = 0; c < 4; ++c) f.rgba.push_back(static_cast<float>(p.rgba[c]));
      if (!p.covered) f.rgba.back() = kCoverageSentinelAlpha;
    }
  runner::CapturedVarying color{"v_Color", 4, {}};
  for (const auto& v : image.vertices)
    for (int c = 0; c < 4; ++c) color.values.push_back(static_cast<float>(v.color[c]));
  f.varyings.push_back(color);
  return f;
}

runner::BackendInfo softpipe_info() {
  runner::BackendInfo info;
  info.kind = runner::BackendKind::Softpipe;
  info.renderer = "softpipe";
  info.fragment.mediump_mantissa_bits = 23;
  return info;
}

ProgramPlan plan_of(const reference::testing::ChapterScene& c) {
  ProgramPlan plan;
  plan.scene = c.scene;
  plan.request.mesh = c.mesh;
  return plan;
}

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
