// Coverage the window positions' derived errors leave open: the check accepts either answer at
// such a pixel, and only there; everywhere else a pixel covered in one image only fails.
#include <algorithm>
#include <memory>

#include <gtest/gtest.h>

#include "reference_frame.h"

namespace shadecheck::check {
namespace {

using testing::frame_of;
using testing::plan_of;
using testing::softpipe_info;

struct Scenario {
  const char* name;
  reference::testing::ChapterScene scene;
};

std::vector<Scenario> scenarios() {
  return {{"LightedCube", reference::testing::lighted_cube(false)},
          {"LightedCube_ambient", reference::testing::lighted_cube(true)},
          {"PointLightedCube", reference::testing::point_lighted_cube(false)},
          {"PointLightedSphere", reference::testing::point_lighted_sphere(false)},
          {"PointLightedSphere_perFragment", reference::testing::point_lighted_sphere(true)}};
}

std::unique_ptr<reference::FrameReference> reference_of(
    const ProgramPlan& plan, const reference::RasterizerOptions& raster) {
  auto frame = std::make_unique<reference::FrameReference>();
  reference::FrameSetup setup;
  setup.raster = raster;
  frame->prepare(plan.scene, plan.request.mesh, reference::host_matrices(plan.scene), setup);
  return frame;
}

std::vector<reference::UndecidedPixel> band_of(const ProgramPlan& plan,
                                               const reference::RasterizerOptions& raster) {
  return reference_of(plan, raster)->undecided_pixels();
}

// The frame with `pixel` as the backend draws it when fragment `answer` wins there (-1: none).
runner::FrameResult with_answer(const ProgramPlan& plan, const reference::RasterizerOptions& raster,
                                runner::FrameResult frame, std::size_t pixel, std::int32_t answer) {
  float* rgba = frame.rgba.data() + pixel * 4;
  if (answer < 0) {
    rgba[3] = kCoverageSentinelAlpha;
    return frame;
  }
  const auto reference = reference_of(plan, raster);
  reference->set_winner(pixel, answer);
  const auto w = static_cast<std::size_t>(frame.width);
  reference::RowAnswers row;
  reference->row(static_cast<int>(pixel / w), row);
  for (std::size_t c = 0; c < 4; ++c) rgba[c] = static_cast<float>(row.exact(c)[pixel % w]);
  return frame;
}

bool covered(const runner::FrameResult& f, std::size_t pixel) {
  return f.rgba[pixel * 4 + 3] != kCoverageSentinelAlpha;
}

// A pixel the reference covers and whose neighbour it does not: on a silhouette's edge.
bool on_edge(const runner::FrameResult& f, std::size_t pixel) {
  const auto w = static_cast<std::size_t>(f.width);
  if (!covered(f, pixel) || pixel % w == 0 || pixel % w + 1 == w) return false;
  return !covered(f, pixel - 1) || !covered(f, pixel + 1);
}

// `plain`: by the plain path (check/frame_path.h).
ProgramRun judged(const ProgramPlan& plan, const runner::FrameResult& frame,
                  const runner::BackendInfo& info, bool plain = false) {
  ProgramRun run;
  ReferenceBuffers buffers;
  buffers.plain = plain;
  judge_frame(plan, frame, info, "mediump", run, buffers);
  return run;
}

runner::BackendInfo llvmpipe_info() {
  runner::BackendInfo info = softpipe_info();
  info.kind = runner::BackendKind::Llvmpipe;
  info.renderer = "llvmpipe";
  return info;
}

// On the chapter's scenes the band is a handful of pixels, not an edge outline: the errors are
// a few ten-thousandths of a pixel, and llvmpipe's snapping hides most of them.
TEST(UndecidedCoverage, TheBandIsAHandfulOfPixelsOnTheChaptersScenes) {
  for (const auto& s : scenarios()) {
    const ProgramPlan plan = plan_of(s.scene);
    for (const auto& raster :
         {reference::llvmpipe_rasterizer(plan.scene.width, plan.scene.height),
          reference::softpipe_rasterizer(plan.scene.width, plan.scene.height)}) {
      const auto band = band_of(plan, raster);
      EXPECT_LE(band.size(), 16u) << s.name;
      for (const auto& u : band) {
        EXPECT_GE(u.candidates.size(), 2u) << s.name;
        EXPECT_TRUE(std::is_sorted(band.begin(), band.end(),
                                   [](const auto& a, const auto& b) { return a.pixel < b.pixel; }));
      }
    }
  }
}

// Inside the band the other answer passes and is counted; outside it, the same change on the
// same silhouette is a coverage failure of one pixel. The plain path takes the same answers.
TEST(UndecidedCoverage, EitherAnswerPassesInsideTheBandAndOnlyThere) {
  int tried = 0;
  for (const auto& s : scenarios()) {
    const ProgramPlan plan = plan_of(s.scene);
    const auto raster = reference::softpipe_rasterizer(plan.scene.width, plan.scene.height);
    const runner::FrameResult frame = frame_of(plan, raster);
    const auto band = band_of(plan, raster);
    // A pixel on the silhouette, where the other answer changes coverage (between two faces of
    // one smooth surface it might be within the bound anyway, and nothing would be taken).
    const auto open_it =
        std::find_if(band.begin(), band.end(), [](const reference::UndecidedPixel& u) {
          return u.candidates[0] < 0 || u.candidates[1] < 0;
        });
    if (open_it == band.end()) continue;
    ++tried;
    const reference::UndecidedPixel& open = *open_it;
    const runner::FrameResult other =
        with_answer(plan, raster, frame, open.pixel, open.candidates[1]);
    for (const bool plain : {false, true}) {
      const ProgramRun inside = judged(plan, other, softpipe_info(), plain);
      EXPECT_EQ(inside.judgement.verdict, Verdict::Pass)
          << s.name << ": " << inside.judgement.reason;
      EXPECT_EQ(inside.comparison.undecided_taken, 1u) << s.name << (plain ? ", plain" : "");
      EXPECT_EQ(inside.comparison.undecided_pixels, band.size())
          << s.name << (plain ? ", plain" : "");
    }

    // The first pixel on a silhouette's edge outside the band.
    const auto in_band = [&](std::size_t p) {
      return std::any_of(band.begin(), band.end(), [&](const auto& u) { return u.pixel == p; });
    };
    std::size_t outside = 0;
    for (std::size_t p = 0; p < frame.rgba.size() / 4; ++p)
      if (on_edge(frame, p) && !in_band(p)) {
        outside = p;
        break;
      }
    ASSERT_NE(outside, 0u) << s.name;
    runner::FrameResult wrong = frame;
    wrong.rgba[outside * 4 + 3] = kCoverageSentinelAlpha;
    for (const bool plain : {false, true}) {
      const ProgramRun beyond = judged(plan, wrong, softpipe_info(), plain);
      EXPECT_EQ(beyond.judgement.verdict, Verdict::FailCoverage) << s.name;
      EXPECT_EQ(beyond.comparison.coverage_mismatches, 1u) << s.name << (plain ? ", plain" : "");
      EXPECT_EQ(beyond.comparison.undecided_taken, 0u) << s.name << (plain ? ", plain" : "");
    }
  }
  EXPECT_GT(tried, 0) << "no chapter scene has an undecided pixel";
}

// The reference's own frame has nothing to take: every pixel is its own answer.
TEST(UndecidedCoverage, TheReferencesOwnFrameTakesNoOtherAnswer) {
  for (const auto& s : scenarios()) {
    const ProgramPlan plan = plan_of(s.scene);
    const auto raster = reference::llvmpipe_rasterizer(plan.scene.width, plan.scene.height);
    const ProgramRun run = judged(plan, frame_of(plan, raster), llvmpipe_info());
    EXPECT_EQ(run.judgement.verdict, Verdict::Pass) << s.name << ": " << run.judgement.reason;
    EXPECT_EQ(run.comparison.undecided_taken, 0u) << s.name;
    EXPECT_EQ(run.comparison.depth_order_ties, 0u) << s.name;
  }
}

}  // namespace
}  // namespace shadecheck::check
