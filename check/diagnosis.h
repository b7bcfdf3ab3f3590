// Which other lighting model a failing image matches: the mistakes a person makes in the
// chapter's programs, each applied to the scene's model and evaluated, and named when it
// explains the backend's image where the scene's model does not.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "check/compare.h"
#include "check/plan.h"
#include "reference/evaluate.h"
#include "reference/tolerance.h"

namespace shadecheck::check {

// A model that explains the image, and how many pixels it still leaves beyond the bound.
struct ModelFit {
  std::string description;
  std::size_t beyond = 0;
};

// The sentence for the models that explain an image (any order): the best, or the best two
// when the image cannot tell them apart; nothing when there are none.
std::optional<std::string> name_fits(std::vector<ModelFit> fits);

// A sentence naming the model the image matches ("the clamp at 0 dropped (...)"), or two when
// two fit about equally; nothing when none explains nearly every pixel. Only the mistakes the
// scene's model can make are tried: a point light has no direction to flip, a scene without
// an ambient light no ambient term to lose.
std::optional<std::string> diagnose(const ProgramPlan& plan, const runner::FrameResult& frame,
                                    const reference::EvaluationOptions& exact_options,
                                    const reference::ToleranceImage& bounds);

}  // namespace shadecheck::check
