// The reference's side of one program on one backend: evaluate, bound, compare, judge.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "check/backend_rasterizer.h"
#include "check/conformance.h"
#include "check/coverage_diagnosis.h"
#include "check/diagnosis.h"
#include "check/open_answers.h"
#include "check/fidelity.h"
#include "reference/tolerance.h"
#include "report/html_page.h"

namespace shadecheck::check {

namespace {

using reference::PrecisionModel;

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

std::optional<reference::DeclaredPrecision> declared_from(const std::string& p) {
  if (p == "highp") return reference::DeclaredPrecision::Highp;
  if (p == "mediump") return reference::DeclaredPrecision::Mediump;
  if (p == "lowp") return reference::DeclaredPrecision::Lowp;
  return std::nullopt;
}

// The precision the backend evaluates a stage in: fp16 where it runs the declared mediump as
// binary16 (llvmpipe with F16C measures 10 mantissa bits), fp32 otherwise.
PrecisionModel effective_model(const std::string& declared,
                               const runner::StagePrecision& measured) {
  const bool relaxed = declared == "mediump" || declared == "lowp";
  const int bits =
      declared == "lowp" ? measured.lowp_mantissa_bits : measured.mediump_mantissa_bits;
  return relaxed && bits > 0 && bits <= 10 ? PrecisionModel::Fp16 : PrecisionModel::Fp32;
}

}  // namespace

void judge_frame(const ProgramPlan& plan, const runner::FrameResult& frame,
                 const runner::BackendInfo& info, const std::string& declared_fragment_precision,
                 ProgramRun& run, ReferenceBuffers& buffers) {
  const auto& s = plan.scene;
  const bool per_fragment = s.model.evaluation == scene::Evaluation::PerFragment;
  run.declared_fragment_precision = declared_fragment_precision;
  run.fragment_model = effective_model(declared_fragment_precision, info.fragment);
  run.backend_frame_ms = frame.frame_ms;
  run.backend_first_frame_ms = frame.first_frame_ms;
  run.width = s.width;
  run.height = s.height;
  // The report's images are written by the pass; their storage is the report's, made up front.
  if (buffers.keep_images) {
    const std::size_t pixels =
        static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height);
    run.reference_rgba.resize(pixels * 4);
    run.error.resize(pixels);
  }

  // Reference and comparison: one pass (reference/frame_reference.h, check/compare_pass.cpp), or
  // the plain path's images (check/frame_path.h).
  const auto start = std::chrono::steady_clock::now();
  reference::FrameSetup setup;
  setup.raster = backend_rasterizer(info, s);
  setup.vertex_model = PrecisionModel::Fp32;  // the chapter's vertex shaders are highp
  setup.fragment_model = run.fragment_model;
  setup.tolerance.vertex = {PrecisionModel::Fp32, reference::DeclaredPrecision::Highp};
  setup.tolerance.fragment = {run.fragment_model, declared_from(declared_fragment_precision)};
  setup.defer_coverage = true;  // the pass covers each block of rows as it comes to it
  setup.team = &buffers.pass.team();
  FastPath fast(buffers.frame, buffers.pass);
  if (buffers.plain && !buffers.plain_path) buffers.plain_path.emplace();
  FramePath& path = buffers.plain ? static_cast<FramePath&>(*buffers.plain_path) : fast;
  const auto host = reference::host_matrices(s);
  path.prepare(s, plan.request.mesh, host, setup);
  run.reference_setup_ms = ms_since(start);
  const auto pass_start = std::chrono::steady_clock::now();
  // The pass's threads are kept for the next frame, and ended before any fork
  // (fastpath/thread_team.h).
  std::vector<std::size_t> beyond, mismatched;
  std::vector<float> model_rgba;
  const FrameImages images{buffers.keep_bounds || buffers.keep_images ? &buffers.bounds : nullptr,
                           buffers.keep_images ? &run.reference_rgba : nullptr,
                           buffers.keep_images ? &run.error : nullptr,
                           &beyond,
                           &mismatched,
                           buffers.keep_images ? &model_rgba : nullptr};
  run.comparison = path.compare(frame, images);
  run.reference_pass_ms = ms_since(pass_start);
  // Where GL leaves the backend another answer (check/open_answers.h): finding the undecided
  // pixels is part of every frame's cost, judging them again only of a frame that would fail.
  run.comparison = take_open_answers(frame, path, images, std::move(run.comparison));
  run.reference_ms = ms_since(start);
  const auto compare_start = std::chrono::steady_clock::now();
  compare_vertices(frame, path.exact_vertices(), per_fragment, &path.vertex_bounds(),
                   run.comparison, &path.position_bounds(), plan.outputs);
  run.compare_ms = ms_since(compare_start);
  const auto& c = run.comparison;

  // The inspector's planes, compressed now so that the run does not hold them whole.
  if (buffers.keep_images) {
    run.model_plane = float_plane(model_rgba);
    std::vector<float> bound_rgba;
    bound_rgba.reserve(buffers.bounds.bound.size() * 4);
    for (const glm::dvec4& b : buffers.bounds.bound)
      for (int k = 0; k < 4; ++k) bound_rgba.push_back(static_cast<float>(b[k]));
    run.bound_plane = float_plane(bound_rgba);
  }

  // The diagnosis only for a failure: it re-evaluates the scene under five other models.
  std::optional<std::string> diagnosis;
  if (c.coverage_mismatches > 0 || c.pixels.beyond_bound > 0) {
    if (!buffers.keep_bounds && !buffers.keep_images) {  // the pass again for the bounds alone
      const FrameImages bounds_only{&buffers.bounds, nullptr, nullptr, nullptr};
      path.compare(frame, bounds_only);
    }
    reference::EvaluationOptions exact_options;
    exact_options.raster = setup.raster;
    diagnosis = diagnose(plan, frame, exact_options, buffers.bounds);
  }
  const std::string coverage =
      c.coverage_mismatches > 0 ? describe_coverage(frame, path, mismatched) : "";
  run.judgement = judge(run.comparison, diagnosis, plan.scene.nothing_drawn, coverage);
  judge_fidelity(plan, frame, setup, run, path);  // check/fidelity.h
  if (buffers.keep_images) run.backend_rgba = frame.rgba;
}

}  // namespace shadecheck::check
