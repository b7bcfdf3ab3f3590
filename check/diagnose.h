// What a broken program computes instead: the lighting models a person is likely to have written
// by mistake, each evaluated and compared with the backend's image.
#pragma once

#include <optional>
#include <string>

#include "check/plan.h"
#include "reference/evaluate.h"
#include "reference/tolerance.h"
#include "runner/backend.h"

namespace shadecheck::check {

// The alternative model that explains `frame` (nearly every pixel it predicts within `bounds`),
// the one that leaves the fewest pixels beyond them when several do, in words ("the clamp at 0
// dropped ..."); nullopt when none does. It re-evaluates the scene under five other models.
std::optional<std::string> diagnose(const ProgramPlan& plan, const runner::FrameResult& frame,
                                    const reference::EvaluationOptions& exact_options,
                                    const reference::ToleranceImage& bounds, bool per_fragment);

}  // namespace shadecheck::check
