// From figures to a verdict a person can act on.
#pragma once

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
// Empty: nothing was compared (no pixel covered in both images, or no vertex output), so the
// run shows nothing about the program: not a pass, unless the scene says nothing is drawn.
enum class Verdict { Pass, FailTolerance, FailCoverage, FailVertex, Unbounded, BackendError, Timeout, Crashed, OutOfMemory,
                     PortFailed, FailVsOriginal, Empty };

std::string_view to_string(Verdict verdict);
bool is_failure(Verdict verdict);

// The verdict of a draw that did not give a frame: timeout, crashed, out-of-memory, or the
// backend's error for the rest.
Verdict verdict_for(runner::RunStatus status);

struct Judgement {
  Verdict verdict = Verdict::Pass;
  std::string reason;  // one or two sentences; empty for a pass
};

// Judges a comparison. `diagnosis`, when given, names the lighting model the backend's image
// matches instead of the scene's ("the clamp at 0 dropped"). `nothing_drawn`: the scene expects
// no pixel on screen. `coverage`: what the coverage mismatches look like (describe_coverage()).
Judgement judge(const Comparison& comparison, const std::optional<std::string>& diagnosis, bool nothing_drawn = false,
                const std::string& coverage = "");

}  // namespace shadecheck::check
