// The figures behind the verdicts: one backend's pixels sorted by what the spec says about them,
// a program against a stable reference, and the reference against itself. Plain buffers in,
// figures out; nothing here runs GL.
#pragma once

#include <vector>

#include "check/plan.h"
#include "extremes/study.h"
#include "reference/evaluate.h"
#include "reference/tolerance.h"
#include "runner/backend.h"
#include "runner/draw_request.h"

namespace shadecheck::extremes {

// The pixels (row 0 at the bottom) whose depth order the spec does not fix: a fragment there is
// within kSpecDepthResolution of another, or of the clear value 1.0, or of the near plane's 0.
// From the reference's own rasterisation of `exact`'s clip positions with `raster`'s rules.
// Nonzero entries: 1 a tie between fragments, 2 a fragment at the depth limits, 3 both.
std::vector<unsigned char> depth_ambiguous_pixels(const reference::ReferenceImage& exact,
                                                  const scene::Mesh& mesh,
                                                  reference::RasterizerOptions raster);

// `exact` and `bounds` are the reference of the program's own formulation (what judge_frame
// compared against); `stability` marks the pixels where the reference is unstable.
PixelCensus take_census(const runner::FrameResult& frame, const reference::ReferenceImage& exact,
                        const reference::ToleranceImage& bounds,
                        const ReferenceStability& stability,
                        const std::vector<unsigned char>& depth_ambiguous);

ErrorFigures error_figures(const runner::FrameResult& frame,
                           const reference::ReferenceImage& stable);
ErrorFigures error_figures(const reference::ReferenceImage& model,
                           const reference::ReferenceImage& stable);

// max over RGB of |backend - exact| per pixel, row 0 at the bottom: NaN where either is not
// finite (the heatmap paints it cyan), infinity where coverage differs (magenta).
std::vector<float> error_image(const runner::FrameResult& frame,
                               const reference::ReferenceImage& exact);

// E, S and S' (study.h) on llvmpipe's coverage, and the fp32 and fp16 models' drift from S.
ReferenceStability reference_stability(const check::ProgramPlan& plan);

}  // namespace shadecheck::extremes
