// The sweep on real backends: the shape of its results, not its times.
#include <algorithm>
#include <map>

#include <gtest/gtest.h>

#include "tradeoff/measure.h"
#include "tradeoff/report.h"

namespace shadecheck::tradeoff {
namespace {

const std::string kShaders = std::string(SHADECHECK_SOURCE_DIR) + "/shaders/";

// The sphere pair on llvmpipe at 200 px, from 4 divisions to 256 (past 16-bit indices), with
// 13, the samples' own tessellation, among them. Run once for all the tests below.
const SweepResult& sphere_sweep() {
  static const SweepResult result = [] {
    SweepOptions options;
    options.scenes = {kShaders + "PointLightedSphere.scene.toml"};
    options.divisions = {4, 13, 32, 128, 256};
    options.canvases = {200};
    options.backends = {SweepBackend::Llvmpipe};
    options.ported = false;
    options.timed_frames = 4;
    return run_sweep(options);
  }();
  return result;
}

std::vector<const Point*> series(const SweepResult& r, scene::Evaluation evaluation,
                                 const std::string& precision) {
  std::vector<const Point*> out;
  for (const auto& p : r.points)
    if (p.config.evaluation == evaluation && p.config.precision == precision &&
        p.config.form == ProgramForm::Source)
      out.push_back(&p);
  std::sort(out.begin(), out.end(),
            [](auto* a, auto* b) { return a->config.divisions < b->config.divisions; });
  return out;
}

TEST(Sweep, MeasuresEveryConfiguration) {
  const auto& r = sphere_sweep();
  EXPECT_FALSE(r.input_error);
  ASSERT_EQ(r.points.size(), 5u * 3u);  // per-vertex in its own precision; per-fragment in two
  for (const auto& p : r.points) {
    EXPECT_TRUE(p.measured) << describe(p.config) << ": " << p.failure;
    EXPECT_GT(p.timing.median_ms, 0.0);
    EXPECT_GE(p.timing.frames, 3u);
    EXPECT_GT(p.fragments, 10000u);
    EXPECT_EQ(p.vertices,
              static_cast<std::size_t>((p.config.divisions + 1) * (p.config.divisions + 1)));
    EXPECT_EQ(p.triangles, static_cast<std::size_t>(2 * p.config.divisions * p.config.divisions));
  }
}

TEST(Sweep, ErrorFallsAsDivisionsGrow) {
  const auto& r = sphere_sweep();
  for (const auto& [evaluation, precision] : {std::pair{scene::Evaluation::PerVertex, "mediump"},
                                              std::pair{scene::Evaluation::PerFragment, "mediump"},
                                              std::pair{scene::Evaluation::PerFragment, "highp"}}) {
    const auto points = series(r, evaluation, precision);
    ASSERT_EQ(points.size(), 5u);
    for (std::size_t i = 1; i < points.size(); ++i) {
      const auto& a = points[i - 1]->error;
      const auto& b = points[i]->error;
      const std::string where = describe(points[i]->config);
      EXPECT_LT(b.max_abs, a.max_abs) << where;
      EXPECT_LT(b.mean_abs, a.mean_abs) << where;
      EXPECT_LE(b.p99_abs, a.p99_abs) << where;
      EXPECT_LE(b.share_over_one_step, a.share_over_one_step) << where;
      EXPECT_LE(b.coverage_mismatches, a.coverage_mismatches) << where;
    }
    // Past 16-bit indices the mesh is still drawn whole: 32-bit ones, and the silhouette closes.
    EXPECT_EQ(points.back()->vertices, 66049u);
    EXPECT_LT(points.back()->error.coverage_mismatches, 10u);
  }
  // Per-fragment highp at 256 divisions is within one 8-bit step everywhere.
  EXPECT_LT(series(r, scene::Evaluation::PerFragment, "highp").back()->error.max_abs, kOneStep);
  // And error falls at least as fast as the facet size (slope <= -1 in log-log).
  for (const auto& f : fit_slopes(r.points, ErrorMetric::Mean))
    EXPECT_LT(f.slope, -1.0) << f.series.program;
}

TEST(Sweep, PerFragmentAtTheReferencesOwnTessellationIsWithinTolerance) {
  // Against the reference of the very mesh drawn (the check's verdict): the backend computes
  // the tessellated model right at every division, 256 (drawn with 32-bit indices) included,
  // whatever its distance from the true sphere.
  const auto& r = sphere_sweep();
  for (const auto& p : r.points) EXPECT_EQ(p.verdict, "pass") << describe(p.config);
}

TEST(Sweep, MediumpCostsAccuracyOnlyWhereTheBackendRunsItInFp16) {
  const auto& r = sphere_sweep();
  ASSERT_EQ(r.backends.size(), 1u);
  if (r.backends[0].info.fragment.mediump_mantissa_bits != 10)
    GTEST_SKIP() << "llvmpipe runs mediump in fp32 here";
  const auto mediump = series(r, scene::Evaluation::PerFragment, "mediump").back()->error;
  const auto highp = series(r, scene::Evaluation::PerFragment, "highp").back()->error;
  // fp16 leaves about 1e-3 in most pixels: a floor the tessellation cannot go under.
  EXPECT_GT(mediump.p99_abs, 4.0 * highp.p99_abs);
  EXPECT_GT(mediump.p99_abs, 2e-4);
}

TEST(Sweep, JsonPointsHaveEveryDocumentedField) {
  const auto doc = sweep_json(sphere_sweep());
  ASSERT_TRUE(doc["points"].is_array());
  for (const auto& p : doc["points"]) {
    for (const char* field :
         {"evaluation", "precision", "backend", "geometry", "divisions", "canvas", "mean_abs_error",
          "max_abs_error", "p99_abs_error", "share_over_one_step", "ms_per_frame", "ms_spread",
          "vertices", "fragments", "program_form", "spirv_opt"})
      EXPECT_TRUE(p.contains(field)) << field;
    EXPECT_TRUE(p["evaluation"] == "per-vertex" || p["evaluation"] == "per-fragment");
    EXPECT_TRUE(p["precision"] == "highp" || p["precision"] == "mediump");
    EXPECT_EQ(p["geometry"], "sphere");
    EXPECT_EQ(p["backend"], "llvmpipe");
  }
  std::string why;
  const auto back = points_from_json(doc, why);
  ASSERT_TRUE(back.has_value()) << why;
  ASSERT_EQ(back->size(), sphere_sweep().points.size());
  for (std::size_t i = 0; i < back->size(); ++i) {
    EXPECT_DOUBLE_EQ((*back)[i].error.max_abs, sphere_sweep().points[i].error.max_abs);
    EXPECT_EQ((*back)[i].config.divisions, sphere_sweep().points[i].config.divisions);
  }
}

// llvmpipe with its CPU caps limited in the child (runner's ChildEnvironment) runs mediump in
// fp32; the SPIR-V axis draws ported programs with spirv-opt off and on; the cube has no divisions.
TEST(Sweep, Fp32LlvmpipePortsAndTheCube) {
  SweepOptions options;
  options.scenes = {kShaders + "PointLightedCube_perFragment.scene.toml"};
  options.canvases = {120};
  options.backends = {SweepBackend::Llvmpipe, SweepBackend::LlvmpipeFp32};
  options.precisions = {"mediump"};
  options.timed_frames = 3;
  const auto r = run_sweep(options);
  ASSERT_FALSE(r.input_error);
  ASSERT_EQ(r.points.size(),
            2u * 2u * 3u);  // 2 programs (with the per-vertex sibling), 2 backends, 3 forms
  std::map<SweepBackend, int> mediump_bits;
  for (const auto& b : r.backends) mediump_bits[b.backend] = b.info.fragment.mediump_mantissa_bits;
  EXPECT_EQ(mediump_bits[SweepBackend::LlvmpipeFp32], 23);
  for (const auto& p : r.points) {
    EXPECT_TRUE(p.measured) << describe(p.config) << ": " << p.failure;
    EXPECT_EQ(p.config.divisions, 0);
    EXPECT_EQ(p.vertices, 24u);
    EXPECT_EQ(p.verdict, "pass") << describe(p.config);
    EXPECT_EQ(p.error.coverage_mismatches, 0u);  // the cube's reference reproduces the coverage
    if (p.config.evaluation == scene::Evaluation::PerFragment &&
        p.config.backend == SweepBackend::LlvmpipeFp32) {
      EXPECT_LT(p.error.max_abs, 1e-5)
          << "fp32 per-fragment lighting is the exact answer to a few ULPs";
    }
    if (p.config.evaluation == scene::Evaluation::PerVertex) {
      EXPECT_GT(p.error.max_abs, 0.05) << "Figure 8.18";
    }
  }
  const auto doc = sweep_json(r);
  EXPECT_TRUE(doc["points"][0]["divisions"].is_null());
}

TEST(Sweep, AMissingSceneIsBadInput) {
  SweepOptions options;
  options.scenes = {kShaders + "NoSuchScene.scene.toml"};
  const auto r = run_sweep(options);
  EXPECT_TRUE(r.input_error);
  EXPECT_TRUE(r.points.empty());
}

}  // namespace
}  // namespace shadecheck::tradeoff
