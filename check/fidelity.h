// Fidelity beside conformance: the image against the reference in the precision the backend was
// measured to compute in, with the bound derived for that precision alone.
//
// The conformance bound (reference/tolerance.h) is the looser of the backend's arithmetic and
// GLSL ES's minimum for the declared precision, as the specification allows: on a backend that
// computes mediump in fp32 (softpipe, llvmpipe without F16C) a mediump shader may be 2^-10
// relative from exact. A program that drops a normalize then still conforms, 1e-2 from exact
// where fp32 arithmetic would put it within 1e-6: nothing the backend's precision explains. Such
// a run passes with a `suspicious` finding, and fails under `check --strict`.
//
// When the measured precision is as loose as the declared one (fp16 for mediump, which is
// exactly mediump's minimum) the conformance judgement is the fidelity judgement, and no second
// pass is made. A highp shader gets none either: highp's minimum (2^-16 relative) is within a
// factor 128 of fp32's rounding, so a mistake the size of a forgotten normalize is already
// beyond the conformance bound. Otherwise the frame is prepared again with no declared
// precision's allowance and the pixel pass gives the figures.
//
// Suspicious: more than max(kSuspiciousMinPixels, kSuspiciousFraction of the pixels compared)
// are beyond the fidelity bound, and the worst of them is more than kSuspiciousFactor times its
// bound. The bound is a worst case per pixel, so a correct program stays within it; the margins
// keep single edge pixels (a coverage corner, a depth-order tie) from making a finding.
#pragma once

#include <cstddef>
#include <string>

#include "check/conformance.h"
#include "check/frame_path.h"

namespace shadecheck::check {

inline constexpr std::size_t kSuspiciousMinPixels = 16;
inline constexpr double kSuspiciousFraction = 1e-3;
inline constexpr double kSuspiciousFactor = 4.0;

// Whether figures this far outside the measured precision's bound make a run suspicious.
bool is_suspicious(std::size_t pixels_beyond_bound, std::size_t pixels_compared,
                   double bound_factor);

// Fills run.fidelity for a run whose judgement is a pass (any other run is left without one).
// `setup` is the frame's conformance set-up; `path`, which judged it, is prepared again when a
// pass of its own is needed (the run's images and the bound image are left as the conformance
// judgement made them).
void judge_fidelity(const ProgramPlan& plan, const runner::FrameResult& frame,
                    const reference::FrameSetup& setup, ProgramRun& run, FramePath& path);

// One sentence on a suspicious run: how far outside the measured precision it is and what the
// alternative models make of it. Empty for a run that is not suspicious.
std::string suspicious_summary(const ProgramRun& run);

// `check --strict`: every passing run with a suspicious finding becomes fail-fidelity.
void apply_strict(CheckResult& result);

}  // namespace shadecheck::check
