// judge_frame on frames made from the reference itself: a frame the reference agrees with passes,
// and one whose bounds overflow the declared precision is "unbounded", not a pass.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "check/report_writer.h"
#include "reference_frame.h"

namespace shadecheck::check {
namespace {

using testing::frame_of;
using testing::plan_of;
using testing::softpipe_info;

TEST(JudgeFrame, TheReferencesOwnFramePasses) {
  const ProgramPlan plan = plan_of(reference::testing::lighted_cube(true));
  const auto frame =
      frame_of(plan, reference::softpipe_rasterizer(plan.scene.width, plan.scene.height));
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
  c.scene.lights.front().color = glm::dvec3(1e5);
  const ProgramPlan plan = plan_of(c);
  const auto frame =
      frame_of(plan, reference::softpipe_rasterizer(plan.scene.width, plan.scene.height));
  ProgramRun run;
  ReferenceBuffers buffers;
  judge_frame(plan, frame, softpipe_info(), "mediump", run, buffers);
  EXPECT_EQ(run.comparison.pixels.beyond_bound, 0u);
  EXPECT_GT(run.comparison.pixels.unbounded, 10000u);
  EXPECT_EQ(run.judgement.verdict, Verdict::Unbounded) << run.judgement.reason;
  EXPECT_NE(run.judgement.reason.find("no finite derived bound"), std::string::npos)
      << run.judgement.reason;
}

TEST(JudgeFrame, KeepsTheBoundsAndImagesItIsAskedFor) {
  const ProgramPlan plan = plan_of(reference::testing::lighted_cube(true));
  const auto frame =
      frame_of(plan, reference::softpipe_rasterizer(plan.scene.width, plan.scene.height));
  const std::size_t pixels =
      static_cast<std::size_t>(plan.scene.width) * static_cast<std::size_t>(plan.scene.height);

  // By default a run keeps the report's images, the inspector's planes of each pixel's bound and
  // of the model's colour among them, compressed.
  ProgramRun with_images;
  ReferenceBuffers defaults;
  judge_frame(plan, frame, softpipe_info(), "mediump", with_images, defaults);
  ASSERT_EQ(with_images.judgement.verdict, Verdict::Pass) << with_images.judgement.reason;
  EXPECT_EQ(with_images.reference_rgba.size(), pixels * 4);
  EXPECT_EQ(with_images.error.size(), pixels);
  EXPECT_EQ(with_images.backend_rgba, frame.rgba);
  EXPECT_EQ(defaults.bounds.bound.size(), pixels);
  EXPECT_FALSE(with_images.bound_plane.empty());
  EXPECT_FALSE(with_images.model_plane.empty());

  // Without images the figures are the same; with keep_bounds every pixel's bound is there.
  ProgramRun figures_only;
  ReferenceBuffers asked;
  asked.keep_images = false;
  asked.keep_bounds = true;
  judge_frame(plan, frame, softpipe_info(), "mediump", figures_only, asked);
  EXPECT_TRUE(figures_only.reference_rgba.empty());
  EXPECT_TRUE(figures_only.error.empty());
  EXPECT_TRUE(figures_only.backend_rgba.empty());
  EXPECT_TRUE(figures_only.bound_plane.empty());
  EXPECT_TRUE(figures_only.model_plane.empty());
  EXPECT_EQ(figures_only.comparison.pixels_compared, with_images.comparison.pixels_compared);
  EXPECT_EQ(figures_only.comparison.pixels.max_abs, with_images.comparison.pixels.max_abs);
  EXPECT_EQ(figures_only.comparison.pixels.p99_abs, with_images.comparison.pixels.p99_abs);
  ASSERT_EQ(asked.bounds.bound.size(), pixels);
  EXPECT_EQ(asked.bounds.max_bound,
            glm::dvec4(with_images.comparison.max_bound[0], with_images.comparison.max_bound[1],
                       with_images.comparison.max_bound[2], with_images.comparison.max_bound[3]));

  // A frame that fails gets its bounds for the diagnosis even unasked: the same ones.
  auto darker = frame;
  for (std::size_t i = 0; i < pixels; ++i)
    if (darker.rgba[4 * i + 3] != kCoverageSentinelAlpha) darker.rgba[4 * i] *= 0.5F;
  ProgramRun failed;
  ReferenceBuffers unasked;
  unasked.keep_images = false;
  judge_frame(plan, darker, softpipe_info(), "mediump", failed, unasked);
  EXPECT_NE(failed.judgement.verdict, Verdict::Pass);
  ASSERT_EQ(unasked.bounds.bound.size(), pixels);
  EXPECT_EQ(unasked.bounds.bound, asked.bounds.bound);
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// check --report writes each run's files once it is judged and keeps only its figures, so that
// a report of many runs holds no run's pixels: the files are those write_report writes for a
// run that still holds them, and the pages still show the run's images and heatmap scale.
TEST(JudgeFrame, ARunsReportFilesWrittenOnceJudgedReleaseItsPixels) {
  const ProgramPlan plan = plan_of(reference::testing::lighted_cube(true));
  const auto frame =
      frame_of(plan, reference::softpipe_rasterizer(plan.scene.width, plan.scene.height));
  CheckResult held, streamed;
  held.runs.emplace_back();
  ReferenceBuffers buffers;
  judge_frame(plan, frame, softpipe_info(), "mediump", held.runs.back(), buffers);
  held.runs.back().program = "cube";
  held.runs.back().backend = runner::BackendKind::Softpipe;
  streamed.runs.push_back(held.runs.back());
  ProgramRun& run = streamed.runs.back();
  const double scale = heatmap_scale(run);

  namespace fs = std::filesystem;
  const fs::path root =
      fs::temp_directory_path() / ("shadecheck-run-files-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "held");
  fs::create_directories(root / "streamed");
  Diagnostics diags;
  write_run_files(run, root / "streamed", diags);
  EXPECT_TRUE(run.images_written);
  EXPECT_EQ(run.backend_rgba.capacity() + run.reference_rgba.capacity() + run.error.capacity(), 0U);
  EXPECT_TRUE(run.bound_plane.empty() && run.model_plane.empty());
  EXPECT_TRUE(has_report_images(run));
  EXPECT_EQ(heatmap_scale(run), scale);

  ASSERT_TRUE(write_report(held, root / "held", diags)) << diags.items().size();
  ASSERT_TRUE(write_report(streamed, root / "streamed", diags)) << diags.items().size();
  for (const char* name : {"cube.softpipe.backend.png", "cube.softpipe.reference.png",
                           "cube.softpipe.error.png", "cube.softpipe.pixels.js", "index.md"}) {
    const std::string want = file_text(root / "held" / name);
    EXPECT_FALSE(want.empty()) << name;
    EXPECT_EQ(file_text(root / "streamed" / name), want) << name;
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace shadecheck::check
