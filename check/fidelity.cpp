#include "check/fidelity.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "check/diagnosis.h"
#include "check/open_answers.h"

namespace shadecheck::check {

namespace {

using reference::DeclaredPrecision;
using reference::PrecisionModel;

constexpr const char* kChannels[] = {"red", "green", "blue", "alpha"};

// Whether the declared precision's minimum is looser than the measured model's arithmetic, so
// that the conformance bound allows more than that arithmetic explains. Highp and an unknown
// precision never are, by the rule in fidelity.h.
bool declared_adds_allowance(const std::string& declared, PrecisionModel model) {
  std::optional<DeclaredPrecision> d;
  if (declared == "mediump")
    d = DeclaredPrecision::Mediump;
  else if (declared == "lowp")
    d = DeclaredPrecision::Lowp;
  else
    return false;
  const auto with = reference::stage_arithmetic({model, d});
  const auto without = reference::stage_arithmetic({model, std::nullopt});
  // The declared range only ever narrows the model's (a bound beyond it is infinite, never a
  // pass), so it is no allowance.
  return with.unit_roundoff > without.unit_roundoff || with.absolute_floor > without.absolute_floor;
}

double bound_factor(const WorstPixel& w) {
  if (w.x < 0) return 0.0;
  const double err = std::fabs(w.observed - w.exact);
  return std::isnan(err) ? std::numeric_limits<double>::infinity() : err / std::max(w.bound, 1e-30);
}

void take_figures(const Comparison& c, Fidelity& f) {
  f.pixels_compared = c.pixels_compared;
  f.pixels_beyond_bound = c.pixels.beyond_bound;
  f.worst = c.worst;
  f.bound_factor = bound_factor(c.worst);
  f.max_bound = c.max_bound;
  f.suspicious = is_suspicious(f.pixels_beyond_bound, f.pixels_compared, f.bound_factor);
}

}  // namespace

bool is_suspicious(std::size_t pixels_beyond_bound, std::size_t pixels_compared,
                   double bound_factor) {
  const double allowed = std::max(static_cast<double>(kSuspiciousMinPixels),
                                  kSuspiciousFraction * static_cast<double>(pixels_compared));
  return static_cast<double>(pixels_beyond_bound) > allowed && bound_factor > kSuspiciousFactor;
}

void judge_fidelity(const ProgramPlan& plan, const runner::FrameResult& frame,
                    const reference::FrameSetup& setup, ProgramRun& run, FramePath& path) {
  run.fidelity.reset();
  if (run.judgement.verdict != Verdict::Pass) return;  // a failure is a finding already
  const auto start = std::chrono::steady_clock::now();
  Fidelity f;
  f.model = run.fragment_model;
  if (!declared_adds_allowance(run.declared_fragment_precision, run.fragment_model)) {
    take_figures(run.comparison, f);
  } else {
    f.own_pass = true;
    reference::FrameSetup own = setup;
    own.tolerance.fragment = {run.fragment_model, std::nullopt};
    path.prepare(plan.scene, plan.request.mesh, reference::host_matrices(plan.scene), own);
    // The figures alone: the report's images and the bound image stay the conformance pass's.
    std::vector<std::size_t> beyond, mismatched;
    const FrameImages figures{nullptr, nullptr, nullptr, &beyond, &mismatched};
    // The answers GL leaves the backend, as the conformance judgement takes them.
    Comparison c = take_open_answers(frame, path, figures, path.compare(frame, figures));
    take_figures(c, f);
    if (f.suspicious) {
      reference::ToleranceImage bounds;
      path.compare(frame, FrameImages{&bounds, nullptr, nullptr, nullptr});
      reference::EvaluationOptions exact_options;
      exact_options.raster = setup.raster;
      f.diagnosis = diagnose(plan, frame, exact_options, bounds);
    }
  }
  f.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  run.fidelity = std::move(f);
}

std::string suspicious_summary(const ProgramRun& run) {
  if (!run.fidelity || !run.fidelity->suspicious) return "";
  const Fidelity& f = *run.fidelity;
  const WorstPixel& w = f.worst;
  const std::string model(reference::to_string(f.model));
  const std::string hint = f.diagnosis
                               ? fmt::format(" The image matches the model with {}.", *f.diagnosis)
                               : std::string(" No alternative lighting model explains the image.");
  return fmt::format(
      "The image conforms to the declared {} precision but is far outside {}, the precision the "
      "backend was measured to compute in: {} of {} pixels are beyond the bound derived for {}; "
      "the "
      "worst, at ({}, {}), is {:.3g} times its bound ({} {:.6f} where the reference has {:.6f}, "
      "bound "
      "{:.2e}).{}",
      run.declared_fragment_precision, model, f.pixels_beyond_bound, f.pixels_compared, model, w.x,
      w.y, f.bound_factor, kChannels[w.channel & 3], w.observed, w.exact, w.bound, hint);
}

void apply_strict(CheckResult& result) {
  for (auto& run : result.runs) {
    if (run.judgement.verdict != Verdict::Pass || !run.fidelity || !run.fidelity->suspicious)
      continue;
    run.judgement = {Verdict::FailFidelity,
                     suspicious_summary(run) + " (--strict makes this a failure.)"};
  }
}

}  // namespace shadecheck::check
