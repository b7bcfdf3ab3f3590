// The one-pass comparison (FrameReference + compare_pixels) against the plain path it must agree
// with (evaluate, tolerance, compare_frame): the same figures on chapter
// scenes, for a backend frame with small errors, errors beyond the bound, a NaN and coverage
// mismatches, on one thread and on three.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "../reference/chapter_scenes.h"
#include "check/compare.h"
#include "fastpath/thread_team.h"
#include "reference/frame_reference.h"
#include "reference/tolerance.h"

namespace shadecheck::check {
namespace {

using reference::PrecisionModel;
using reference::testing::ChapterScene;

struct Models {
  PrecisionModel fragment;
  reference::RasterizerOptions raster;
};

// The modelled image as a backend might draw it: its values, nudged by a deterministic pattern
// (within bound mostly, beyond it at a few pixels), one NaN, and two coverage mismatches. The
// pattern nudges red, or with `grey`, red, green and blue alike (so that a grey scene's three
// channels stay alike in the frame, as a backend's are).
runner::FrameResult frame_from(const reference::ReferenceImage& model,
                               const reference::ReferenceImage& exact, bool grey = false) {
  runner::FrameResult f;
  f.width = model.width;
  f.height = model.height;
  f.rgba.resize(model.pixels.size() * 4);
  int covered = 0;
  for (int y = 0; y < model.height; ++y)
    for (int x = 0; x < model.width; ++x) {
      const auto& p = model.at(x, y);
      float* out =
          f.rgba.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(model.width) +
                           static_cast<std::size_t>(x)) *
                              4;
      for (int c = 0; c < 4; ++c) out[c] = static_cast<float>(p.rgba[c]);
      if (!p.covered) {
        out[3] = kCoverageSentinelAlpha;
        continue;
      }
      ++covered;
      const float nudge = static_cast<float>(((x * 7 + y * 13) % 11) - 5) * 1e-7F;
      for (int c = 0; c < (grey ? 3 : 1); ++c) out[c] += nudge;
      if (covered % 5000 == 0) out[1] += 0.05F;  // beyond any bound here
      if (covered == 7777) out[2] = std::nanf("");
      if (covered == 9999) out[3] = kCoverageSentinelAlpha;  // not drawn where it should be
    }
  f.rgba[3] = 1.0F;  // drawn in the corner, where nothing is
  // Vertex outputs as transform feedback would capture them.
  auto capture = [&](const char* name, int components, auto pick) {
    runner::CapturedVarying v;
    v.name = name;
    v.components = components;
    for (const auto& o : exact.vertices) {
      const glm::dvec4 value = pick(o);
      for (int c = 0; c < components; ++c)
        v.values.push_back(static_cast<float>(value[c]) * (1.0F + 3e-7F));
    }
    f.varyings.push_back(v);
  };
  capture("v_Color", 4, [](const reference::VertexOutput& o) { return o.color; });
  capture("v_Normal", 3,
          [](const reference::VertexOutput& o) { return glm::dvec4(o.normal, 0.0); });
  capture("v_Position", 3,
          [](const reference::VertexOutput& o) { return glm::dvec4(o.world_position, 0.0); });
  return f;
}

void expect_same(const ErrorStats& a, const ErrorStats& b, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.count, b.count);
  EXPECT_EQ(a.beyond_bound, b.beyond_bound);
  EXPECT_EQ(a.unbounded, b.unbounded);
  EXPECT_EQ(a.max_ulp, b.max_ulp);
  EXPECT_EQ(a.max_8bit_steps, b.max_8bit_steps);
  for (std::size_t c = 0; c < 4; ++c) {
    EXPECT_EQ(a.max_abs[c], b.max_abs[c]);
    EXPECT_EQ(a.p99_abs[c], b.p99_abs[c]);
    // compare_frame() sums in the pass's order (compare.h), so the means are the same bits too.
    if (std::isnan(a.mean_abs[c]))
      EXPECT_TRUE(std::isnan(b.mean_abs[c])) << "channel " << c;  // an error of NaN
    else
      EXPECT_EQ(a.mean_abs[c], b.mean_abs[c]) << "channel " << c;
  }
}

// `planted_beyond`: the frame's planted errors are beyond a finite bound somewhere (not where
// every bound is infinite). `grey`: frame_from()'s.
void check_scene(const ChapterScene& c, const Models& m, unsigned threads,
                 bool planted_beyond = true, bool grey = false) {
  SCOPED_TRACE(c.scene.name + " on " + std::to_string(threads) + " threads, fragment " +
               std::string(reference::to_string(m.fragment)));
  reference::EvaluationOptions exact_options;
  exact_options.raster = m.raster;
  reference::EvaluationOptions model_options = exact_options;
  model_options.vertex_precision = PrecisionModel::Fp32;
  model_options.fragment_precision = m.fragment;
  reference::ToleranceOptions tol;
  tol.vertex = {PrecisionModel::Fp32, reference::DeclaredPrecision::Highp};
  tol.fragment = {m.fragment, reference::DeclaredPrecision::Mediump};

  const auto exact = reference::evaluate(c.scene, c.mesh, c.host, exact_options);
  const auto model = reference::evaluate(c.scene, c.mesh, c.host, model_options);
  const auto bounds = reference::tolerance(c.scene, c.mesh, c.host, exact, tol);
  const auto vertex_bounds = reference::vertex_tolerance(c.scene, c.mesh, c.host, exact, tol);
  const bool per_fragment = c.scene.model.evaluation == scene::Evaluation::PerFragment;
  const auto frame = frame_from(model, exact, grey);
  const Comparison before =
      compare_frame(frame, exact, model, bounds, per_fragment, &vertex_bounds);

  reference::FrameReference fr;
  reference::FrameSetup setup;
  setup.raster = m.raster;
  setup.vertex_model = PrecisionModel::Fp32;
  setup.fragment_model = m.fragment;
  setup.tolerance = tol;
  reference::ToleranceImage pass_bounds;
  std::vector<float> rgba, error;
  // Twice, as frame after frame: the second must not see the first's leftovers. The first is
  // covered whole by prepare(), the second (the one judged below) by the pass, block by block,
  // with its set-up shared between two threads where the pass has more than one.
  fastpath::ThreadTeam team(2);
  Comparison after;
  for (int repeat = 0; repeat < 2; ++repeat) {
    setup.defer_coverage = repeat == 1;
    setup.team = repeat == 1 && threads > 1 ? &team : nullptr;
    fr.prepare(c.scene, c.mesh, c.host, setup);
    after = compare_pixels(frame, fr, FrameImages{&pass_bounds, &rgba, &error}, threads);
    compare_vertices(frame, fr.exact_vertices(), per_fragment, &fr.vertex_bounds(), after);
  }

  if (planted_beyond) {
    EXPECT_GT(before.pixels.beyond_bound, 0u);
  }
  EXPECT_EQ(before.coverage_mismatches, 2u);
  EXPECT_EQ(after.pixels_compared, before.pixels_compared);
  EXPECT_EQ(after.coverage_mismatches, before.coverage_mismatches);
  expect_same(after.pixels, before.pixels, "pixels");
  expect_same(after.pixels_vs_model, before.pixels_vs_model, "pixels vs model");
  expect_same(after.model_vs_exact, before.model_vs_exact, "model vs exact");
  expect_same(after.vertices, before.vertices, "vertices");
  EXPECT_EQ(after.vertex_values_compared, before.vertex_values_compared);
  EXPECT_EQ(after.worst.x, before.worst.x);
  EXPECT_EQ(after.worst.y, before.worst.y);
  EXPECT_EQ(after.worst.channel, before.worst.channel);
  EXPECT_EQ(after.worst.bound, before.worst.bound);
  EXPECT_EQ(after.max_bound, before.max_bound);
  for (std::size_t ch = 0; ch < 4; ++ch) {
    if (std::isnan(before.mean_signed[ch]))
      EXPECT_TRUE(std::isnan(after.mean_signed[ch]));  // the NaN pixel's channel
    else
      EXPECT_EQ(after.mean_signed[ch], before.mean_signed[ch]) << "channel " << ch;
    if (std::isnan(before.mean_bound[ch]))
      EXPECT_TRUE(std::isnan(after.mean_bound[ch]));
    else
      EXPECT_EQ(after.mean_bound[ch], before.mean_bound[ch]) << "channel " << ch;
  }
  // The images the pass leaves: the bounds as tolerance() writes them, the report's two.
  EXPECT_EQ(pass_bounds.bound, bounds.bound);
  EXPECT_EQ(pass_bounds.max_bound, bounds.max_bound);
  EXPECT_EQ(pass_bounds.worst_pixel, bounds.worst_pixel);
  EXPECT_EQ(error, error_image(frame, exact));
  ASSERT_EQ(rgba.size(), exact.pixels.size() * 4);
  for (std::size_t i = 0; i < exact.pixels.size(); ++i)
    for (int ch = 0; ch < 4; ++ch)
      ASSERT_EQ(rgba[i * 4 + static_cast<std::size_t>(ch)],
                static_cast<float>(exact.pixels[i].rgba[ch]));
}

void check_chapter_scenes() {
  const auto llvmpipe = reference::llvmpipe_rasterizer(400, 400);
  const auto softpipe = reference::softpipe_rasterizer(400, 400);
  for (unsigned threads : {1U, 3U}) {
    check_scene(reference::testing::lighted_cube(true), {PrecisionModel::Fp16, llvmpipe}, threads);
    check_scene(reference::testing::point_lighted_sphere(false), {PrecisionModel::Fp32, softpipe},
                threads);
    check_scene(reference::testing::point_lighted_sphere(true), {PrecisionModel::Fp16, llvmpipe},
                threads);
    check_scene(reference::testing::point_lighted_cube(true), {PrecisionModel::Fp32, softpipe},
                threads);
    // The white sphere under a grey light, its three colour channels alike in the frame too: the
    // batches that judge red's figures for green and blue (judge_batch.inc), beside those that
    // cannot (the planted green and blue errors).
    for (bool per_fragment : {false, true})
      check_scene(reference::testing::point_lighted_sphere(per_fragment),
                  {PrecisionModel::Fp16, llvmpipe}, threads, true, true);
  }
  // Per fragment, the other branches of the batched stage: a directional light, no ambient term,
  // no clamp, the interpolated normal used as it is; in both fragment models.
  ChapterScene directional = reference::testing::point_lighted_sphere(true);
  directional.scene.name =
      "PointLightedSphere_perFragment lit directionally, unclamped, unnormalised";
  directional.scene.lights.front().kind = scene::LightKind::Directional;
  directional.scene.lights.front().direction = {0.5, 3.0, 4.0};
  directional.scene.ambient.reset();
  directional.scene.model.clamp_cosine = false;
  directional.scene.model.normalize_interpolated_normal = false;
  directional.host = reference::host_matrices(directional.scene);
  check_scene(directional, {PrecisionModel::Fp16, llvmpipe}, 1);
  check_scene(directional, {PrecisionModel::Fp32, softpipe}, 1);
  // A sphere of 8192 triangles: more than each thread keeps gathered for a frame, so its rows
  // gather a triangle at every run (frame_reference.cpp), the same answers.
  for (bool per_fragment : {false, true}) {
    ChapterScene fine = reference::testing::point_lighted_sphere(per_fragment);
    fine.scene.name += " of 64 divisions";
    fine.mesh = scene::make_sphere(64, glm::vec4(1.0f));
    check_scene(fine, {PrecisionModel::Fp16, llvmpipe}, 3);
  }
}

TEST(ComparePass, SameFiguresAsTheImagePathOnChapterScenes) { check_chapter_scenes(); }

// Light beyond double's range: the exact red is infinite on the faces lit most and finite on the
// others; the fp32 model (and the backend's frame made from it) is infinite everywhere, and NaN
// where an infinite colour meets a zero. The batches must give the image path's figures there
// too: infinite errors, errors of NaN (two equal infinities), NaN colours and infinite bounds.
// (Equal infinities in all eight lanes of a batch go the long way in judge_batch.inc; the
// shortcut would change only a mean, and here the runs' ends, judged one pixel at a time, make
// every such mean NaN either way.)
TEST(ComparePass, SameFiguresAsTheImagePathWhereEverythingIsInfinite) {
  ChapterScene c = reference::testing::lighted_cube(true);
  c.scene.name = "LightedCube_ambient lit at 1.5e308";
  c.scene.lights.front().color = glm::dvec3(1.5e308);
  c.scene.ambient = glm::dvec3(1.5e308);
  check_scene(c, {PrecisionModel::Fp32, reference::llvmpipe_rasterizer(400, 400)}, 1, false);
  check_scene(c, {PrecisionModel::Fp32, reference::llvmpipe_rasterizer(400, 400)}, 3, false);
}

void expect_identical(const ErrorStats& a, const ErrorStats& b) {
  EXPECT_EQ(a.count, b.count);
  EXPECT_EQ(a.beyond_bound, b.beyond_bound);
  EXPECT_EQ(a.max_ulp, b.max_ulp);
  EXPECT_EQ(a.max_abs, b.max_abs);
  EXPECT_EQ(a.mean_abs, b.mean_abs);
  EXPECT_EQ(a.p99_abs, b.p99_abs);
}

// Threads take blocks of rows as they come free, so which thread judges which block changes from
// run to run; the figures must not, to the last bit (the means included: they are summed per
// block and added in block order).
TEST(ComparePass, FiguresDoNotDependOnWhichThreadTookWhichBlock) {
  const ChapterScene c = reference::testing::point_lighted_sphere(true);
  reference::FrameSetup setup;
  setup.raster = reference::llvmpipe_rasterizer(400, 400);
  setup.fragment_model = PrecisionModel::Fp16;
  setup.tolerance.vertex = {PrecisionModel::Fp32, reference::DeclaredPrecision::Highp};
  setup.tolerance.fragment = {PrecisionModel::Fp16, reference::DeclaredPrecision::Mediump};
  setup.defer_coverage = true;
  reference::EvaluationOptions exact_options, model_options;
  exact_options.raster = model_options.raster = setup.raster;
  model_options.fragment_precision = PrecisionModel::Fp16;
  const auto frame = frame_from(reference::evaluate(c.scene, c.mesh, c.host, model_options),
                                reference::evaluate(c.scene, c.mesh, c.host, exact_options));
  reference::FrameReference fr;
  std::optional<Comparison> first;
  for (unsigned threads : {1U, 2U, 3U, 5U}) {
    PixelPass pass(threads);
    for (int repeat = 0; repeat < 4; ++repeat) {
      SCOPED_TRACE(std::to_string(threads) + " threads, repeat " + std::to_string(repeat));
      fr.prepare(c.scene, c.mesh, c.host, setup);
      const Comparison cmp = pass.run(frame, fr, FrameImages{});
      if (!first) {
        first = cmp;
        continue;
      }
      expect_identical(cmp.pixels, first->pixels);
      expect_identical(cmp.pixels_vs_model, first->pixels_vs_model);
      expect_identical(cmp.model_vs_exact, first->model_vs_exact);
      for (std::size_t ch = 0; ch < 4; ++ch)  // frame_from plants a NaN in one channel
        EXPECT_TRUE(cmp.mean_signed[ch] == first->mean_signed[ch] ||
                    (std::isnan(cmp.mean_signed[ch]) && std::isnan(first->mean_signed[ch])))
            << "channel " << ch << ": " << cmp.mean_signed[ch] << " against "
            << first->mean_signed[ch];
      EXPECT_EQ(cmp.worst.x, first->worst.x);
      EXPECT_EQ(cmp.worst.y, first->worst.y);
      EXPECT_EQ(cmp.worst.channel, first->worst.channel);
      EXPECT_EQ(cmp.coverage_mismatches, first->coverage_mismatches);
    }
  }
  ASSERT_TRUE(first);
  EXPECT_GT(first->pixels.beyond_bound, 0u);  // frame_from's planted errors: a worst pixel to find
}

}  // namespace
}  // namespace shadecheck::check
