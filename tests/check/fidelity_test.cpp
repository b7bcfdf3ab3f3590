// Fidelity beside conformance on frames made from the reference: a per-fragment sphere whose
// fragment shader forgot to normalize the interpolated normal conforms to mediump's 2^-10 on a
// backend measured to compute in fp32, but is far outside fp32; the chapter's own frame is not.
#include <gtest/gtest.h>

#include "check/backend_rasterizer.h"
#include "check/fidelity.h"
#include "reference_frame.h"

namespace shadecheck::check {
namespace {

using testing::frame_of;
using testing::plan_of;
using testing::softpipe_info;

// The chapter's per-fragment sphere with 21 divisions: thin enough that the forgotten normalize
// stays within mediump's allowance (about 8e-3 from exact against a bound of about 1.5e-2).
ProgramPlan sphere_plan() {
  auto c = reference::testing::point_lighted_sphere(true);
  c.scene.geometry.divisions = 21;
  c.mesh = scene::make_sphere(21, glm::vec4(1.0f));
  return plan_of(c);
}

// What a program that forgot the normalize draws, to the last bit of the exact answer.
runner::FrameResult normalize_dropped_frame(const ProgramPlan& plan,
                                            const reference::RasterizerOptions& raster) {
  ProgramPlan broken = plan;
  broken.scene.model.normalize_interpolated_normal = false;
  return frame_of(broken, raster);
}

runner::BackendInfo llvmpipe_info(int mediump_bits) {
  runner::BackendInfo info;
  info.kind = runner::BackendKind::Llvmpipe;
  info.renderer = "llvmpipe";
  info.subpixel_bits = 8;
  info.fragment.mediump_mantissa_bits = mediump_bits;
  return info;
}

// The coverage rules judge_frame takes for the backend, so that coverage matches.
reference::RasterizerOptions raster_for(const ProgramPlan& plan, const runner::BackendInfo& info) {
  return backend_rasterizer(info, plan.scene);
}

ProgramRun judged(const ProgramPlan& plan, const runner::FrameResult& frame,
                  const runner::BackendInfo& info, const std::string& declared = "mediump") {
  ProgramRun run;
  ReferenceBuffers buffers;
  judge_frame(plan, frame, info, declared, run, buffers);
  return run;
}

TEST(Fidelity, AForgottenNormalizeIsSuspiciousWhereTheBackendComputesInFp32) {
  const ProgramPlan plan = sphere_plan();
  for (const auto& info : {softpipe_info(), llvmpipe_info(23)}) {
    const ProgramRun run =
        judged(plan, normalize_dropped_frame(plan, raster_for(plan, info)), info);
    SCOPED_TRACE(info.renderer);
    EXPECT_EQ(run.judgement.verdict, Verdict::Pass) << run.judgement.reason;
    EXPECT_EQ(run.fragment_model, reference::PrecisionModel::Fp32);
    ASSERT_TRUE(run.fidelity.has_value());
    const Fidelity& f = *run.fidelity;
    EXPECT_TRUE(f.own_pass);
    EXPECT_TRUE(f.suspicious);
    EXPECT_GT(f.pixels_beyond_bound, f.pixels_compared / 10);
    EXPECT_GT(f.bound_factor, 20.0);  // 29 measured
    EXPECT_EQ(f.pixels_compared, run.comparison.pixels_compared);
    ASSERT_TRUE(f.diagnosis.has_value());
    EXPECT_NE(f.diagnosis->find("normalize forgotten"), std::string::npos) << *f.diagnosis;
    const std::string summary = suspicious_summary(run);
    EXPECT_NE(summary.find("far outside fp32"), std::string::npos) << summary;
    EXPECT_NE(summary.find("normalize forgotten"), std::string::npos) << summary;
  }
}

TEST(Fidelity, TheChaptersOwnFrameIsNotSuspicious) {
  const ProgramPlan plan = sphere_plan();
  for (const auto& info : {softpipe_info(), llvmpipe_info(23)}) {
    const ProgramRun run = judged(plan, frame_of(plan, raster_for(plan, info)), info);
    SCOPED_TRACE(info.renderer);
    EXPECT_EQ(run.judgement.verdict, Verdict::Pass) << run.judgement.reason;
    ASSERT_TRUE(run.fidelity.has_value());
    EXPECT_TRUE(run.fidelity->own_pass);
    EXPECT_FALSE(run.fidelity->suspicious);
    EXPECT_EQ(run.fidelity->pixels_beyond_bound, 0u);
    EXPECT_LT(run.fidelity->bound_factor, 1.0);
    EXPECT_EQ(suspicious_summary(run), "");
  }
}

// Where llvmpipe runs mediump as fp16 the conformance bound is already fp16's, mediump's own
// minimum: no second pass, and the conformance figures are the fidelity figures.
TEST(Fidelity, AnFp16BackendNeedsNoSecondPass) {
  const ProgramPlan plan = sphere_plan();
  const auto info = llvmpipe_info(10);
  const ProgramRun run = judged(plan, normalize_dropped_frame(plan, raster_for(plan, info)), info);
  ASSERT_EQ(run.judgement.verdict, Verdict::Pass) << run.judgement.reason;
  EXPECT_EQ(run.fragment_model, reference::PrecisionModel::Fp16);
  ASSERT_TRUE(run.fidelity.has_value());
  EXPECT_FALSE(run.fidelity->own_pass);
  EXPECT_FALSE(run.fidelity->suspicious);
  EXPECT_EQ(run.fidelity->pixels_beyond_bound, 0u);
}

// A highp shader's minimum is close enough to fp32 that the forgotten normalize fails
// conformance outright, and a failure gets no fidelity figures.
TEST(Fidelity, AHighpShaderIsJudgedByConformanceAlone) {
  const ProgramPlan plan = sphere_plan();
  const auto info = softpipe_info();
  const ProgramRun broken =
      judged(plan, normalize_dropped_frame(plan, raster_for(plan, info)), info, "highp");
  EXPECT_EQ(broken.judgement.verdict, Verdict::FailTolerance) << broken.judgement.reason;
  EXPECT_FALSE(broken.fidelity.has_value());
  const ProgramRun right = judged(plan, frame_of(plan, raster_for(plan, info)), info, "highp");
  ASSERT_EQ(right.judgement.verdict, Verdict::Pass) << right.judgement.reason;
  ASSERT_TRUE(right.fidelity.has_value());
  EXPECT_FALSE(right.fidelity->own_pass);
  EXPECT_FALSE(right.fidelity->suspicious);
}

TEST(Fidelity, StrictMakesASuspiciousPassAFailure) {
  const ProgramPlan plan = sphere_plan();
  const auto info = softpipe_info();
  CheckResult result;
  result.runs.push_back(judged(plan, normalize_dropped_frame(plan, raster_for(plan, info)), info));
  result.runs.push_back(judged(plan, frame_of(plan, raster_for(plan, info)), info));
  apply_strict(result);
  EXPECT_EQ(result.runs[0].judgement.verdict, Verdict::FailFidelity);
  EXPECT_TRUE(is_failure(result.runs[0].judgement.verdict));
  EXPECT_EQ(to_string(result.runs[0].judgement.verdict), "fail-fidelity");
  EXPECT_NE(result.runs[0].judgement.reason.find("far outside fp32"), std::string::npos)
      << result.runs[0].judgement.reason;
  EXPECT_EQ(result.runs[1].judgement.verdict, Verdict::Pass) << result.runs[1].judgement.reason;
}

TEST(Fidelity, AHandfulOfPixelsOrASmallFactorIsNotSuspicious) {
  EXPECT_FALSE(is_suspicious(kSuspiciousMinPixels, 1000, 1e6));
  EXPECT_FALSE(is_suspicious(40, 50000, 1e6));  // under 0.1% of the pixels
  EXPECT_FALSE(is_suspicious(30000, 50000, kSuspiciousFactor));
  EXPECT_TRUE(is_suspicious(30000, 50000, 2 * kSuspiciousFactor));
  EXPECT_TRUE(is_suspicious(kSuspiciousMinPixels + 1, 1000, 2 * kSuspiciousFactor));
}

}  // namespace
}  // namespace shadecheck::check
