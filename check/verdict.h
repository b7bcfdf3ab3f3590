// From figures to a verdict a person can act on.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "check/compare.h"
#include "runner/isolated_run.h"

namespace shadecheck::check {

// "pass", or the kind of failure.
// PortFailed and FailVsOriginal come from `check --port` only: the port could not be made
// (validator/port.h refused it), or it drew an image that the reference accepts but that differs
// from the original's beyond the derived bound (check/port_compare.h).
// Unbounded: every value with a finite bound is within it, but some bound is infinite or NaN, so
// those values cannot be judged: not a pass.
// FailFidelity comes from `check --strict` only: a run that would pass, but whose image is far
// outside the precision the backend was measured to compute in (Fidelity::suspicious).
// Empty: nothing was compared (no pixel covered in both images, or no vertex output), so the
// run shows nothing about the program: not a pass, unless the scene says nothing is drawn.
// Unsupported: the backend's context cannot compile the program's GLSL ES version (#version 300
// es without GL_ARB_ES3_compatibility), so nothing was drawn: not a pass, and not the program's
// fault either.
// Flaky comes from `check --retries N` only (check/retries.h): a run that failed, drawn and judged
// again, gave another verdict; reported, and not a failure.
enum class Verdict {
  Pass,
  FailTolerance,
  FailCoverage,
  FailVertex,
  Unbounded,
  BackendError,
  Timeout,
  Crashed,
  OutOfMemory,
  PortFailed,
  FailVsOriginal,
  Empty,
  FailFidelity,
  Unsupported,
  Flaky
};

std::string_view to_string(Verdict verdict);
bool is_failure(Verdict verdict);

// The verdict of a draw that did not give a frame: timeout, crashed, out-of-memory, unsupported,
// or the backend's error for the rest.
Verdict verdict_for(runner::RunStatus status);

struct Judgement {
  Verdict verdict = Verdict::Pass;
  std::string reason;  // one or two sentences; empty for a pass
};

// The image against the reference in the precision the backend was measured to compute in,
// with the bound derived for that precision alone (check/fidelity.h). The conformance bound
// adds GLSL ES's minimum for the declared precision where that is looser, so a program can
// conform to mediump's 2^-10 on a backend that computes in fp32 while being far from what fp32
// arithmetic gives: a mistake the declared precision hides.
struct Fidelity {
  reference::PrecisionModel model = reference::PrecisionModel::Fp32;  // the measured precision
  // Whether it took a pass of its own; without one the conformance bound is already the
  // measured precision's (fp16 for mediump, or a highp shader) and these are its figures.
  bool own_pass = false;
  std::size_t pixels_compared = 0;
  std::size_t pixels_beyond_bound = 0;  // beyond the measured precision's bound
  double bound_factor = 0.0;  // the largest error over its bound, over every pixel and channel
  WorstPixel worst;           // where that is
  std::array<double, 4> max_bound{};
  bool suspicious = false;  // check/fidelity.h says when
  std::optional<std::string>
      diagnosis;    // for a suspicious run: the alternative model that explains it
  double ms = 0.0;  // what its pass and diagnosis cost
};

// Judges a comparison. `diagnosis`, when given, names the lighting model the backend's image
// matches instead of the scene's ("the clamp at 0 dropped"). `nothing_drawn`: the scene expects
// no pixel on screen. `coverage`: what the coverage mismatches look like (describe_coverage()).
Judgement judge(const Comparison& comparison, const std::optional<std::string>& diagnosis,
                bool nothing_drawn = false, const std::string& coverage = "");

}  // namespace shadecheck::check
