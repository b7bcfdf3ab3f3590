#include "check/verdict.h"

#include <fmt/format.h>

namespace shadecheck::check {

Verdict verdict_for(runner::RunStatus status) {
  switch (status) {
    case runner::RunStatus::Timeout:
      return Verdict::Timeout;
    case runner::RunStatus::Crashed:
      return Verdict::Crashed;
    case runner::RunStatus::OutOfMemory:
      return Verdict::OutOfMemory;
    case runner::RunStatus::Unsupported:
      return Verdict::Unsupported;
    default:
      return Verdict::BackendError;
  }
}

std::string_view to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::Pass:
      return "pass";
    case Verdict::FailTolerance:
      return "fail-tolerance";
    case Verdict::FailCoverage:
      return "fail-coverage";
    case Verdict::FailVertex:
      return "fail-vertex";
    case Verdict::Unbounded:
      return "unbounded";
    case Verdict::BackendError:
      return "backend-error";
    case Verdict::Timeout:
      return "timeout";
    case Verdict::Crashed:
      return "crashed";
    case Verdict::OutOfMemory:
      return "out-of-memory";
    case Verdict::PortFailed:
      return "port-failed";
    case Verdict::FailVsOriginal:
      return "fail-vs-original";
    case Verdict::Empty:
      return "empty";
    case Verdict::FailFidelity:
      return "fail-fidelity";
    case Verdict::Unsupported:
      return "unsupported";
    case Verdict::Flaky:
      return "flaky";
  }
  return "fail";
}

// A flaky run is reported as such, but the program's own output was seen to pass or to fail
// otherwise: what fails is the driver's consistency, which the check does not judge.
bool is_failure(Verdict verdict) { return verdict != Verdict::Pass && verdict != Verdict::Flaky; }

namespace {

constexpr const char* kChannels[] = {"red", "green", "blue", "alpha"};

std::string tendency(const Comparison& c) {
  int strongest = 0;
  for (int ch = 1; ch < 3; ++ch) {
    if (std::abs(c.mean_signed[static_cast<std::size_t>(ch)]) >
        std::abs(c.mean_signed[static_cast<std::size_t>(strongest)]))
      strongest = ch;
  }
  const double m = c.mean_signed[static_cast<std::size_t>(strongest)];
  if (std::abs(m) < 1.0 / 255.0) return "";
  return fmt::format(" On average the backend is {} than the reference by {:.4f} in {}.",
                     m < 0 ? "darker" : "brighter", std::abs(m), kChannels[strongest]);
}

}  // namespace

Judgement judge(const Comparison& c, const std::optional<std::string>& diagnosis,
                bool nothing_drawn, const std::string& coverage) {
  const std::string hint =
      diagnosis ? fmt::format(" The image matches the model with {}.", *diagnosis) : "";
  if (c.coverage_mismatches > 0) {
    return {Verdict::FailCoverage,
            fmt::format(
                "{} {} covered in one image but not the other: {}.{}", c.coverage_mismatches,
                c.coverage_mismatches == 1 ? "pixel is" : "pixels are",
                coverage.empty() ? "the geometry the program draws is not the scene's" : coverage,
                hint)};
  }
  if (c.pixels.beyond_bound > 0) {
    const auto& w = c.worst;
    return {Verdict::FailTolerance,
            fmt::format("{} of {} pixels differ from the exact lighting beyond the derived bound; "
                        "the worst, at ({}, {}), "
                        "has {} {:.6f} where the reference has {:.6f} (bound {:.2e}).{}{}",
                        c.pixels.beyond_bound, c.pixels_compared, w.x, w.y, kChannels[w.channel],
                        w.observed, w.exact, w.bound, tendency(c), hint)};
  }
  if (c.positions.beyond_bound > 0) {
    return {
        Verdict::FailVertex,
        fmt::format(
            "{} of {} vertices leave the vertex stage with gl_Position beyond its bound (max error "
            "{:.2e}): "
            "the positions the program computes are not the scene's, although the image may be.{}",
            c.positions.beyond_bound, c.positions.count, c.positions.max_abs_error(), hint)};
  }
  if (c.vertices.beyond_bound > 0) {
    return {Verdict::FailVertex, fmt::format("{} of {} vertices leave the vertex stage with "
                                             "outputs beyond the bound (max error {:.2e}).{}",
                                             c.vertices.beyond_bound, c.vertices.count,
                                             c.vertices.max_abs_error(), hint)};
  }
  if (c.pixels.unbounded > 0 || c.vertices.unbounded > 0) {
    const bool pixels = c.pixels.unbounded > 0;
    return {
        Verdict::Unbounded,
        fmt::format(
            "{} of {} {} have no finite derived bound (the error analysis overflows the declared "
            "precision's range or divides by a value its error could make zero there), so they "
            "cannot "
            "be judged; every other {} is within its bound.{}",
            pixels ? c.pixels.unbounded : c.vertices.unbounded,
            pixels ? c.pixels.count : c.vertices.count, pixels ? "pixels" : "vertices",
            pixels ? "pixel" : "vertex", hint)};
  }
  if (c.pixels_compared == 0 && !nothing_drawn) {
    return {Verdict::Empty,
            "no pixel is covered in both the backend's image and the reference's, so nothing about "
            "the program was "
            "compared; the scene draws nothing on its canvas (say [canvas] nothing_drawn = true "
            "where that is meant)"};
  }
  return {Verdict::Pass, ""};
}

}  // namespace shadecheck::check
