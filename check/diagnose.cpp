#include "check/diagnose.h"

#include "check/compare.h"

namespace shadecheck::check {

namespace {

// Lighting models a broken program might compute instead, named as a person would say it.
struct Variant {
  const char* description;
  void (*apply)(scene::Scene&);
};

const Variant kVariants[] = {
    {"the clamp at 0 dropped (dot(L, N) not passed through max(..., 0.0))",
     [](scene::Scene& s) { s.model.clamp_cosine = false; }},
    {"the ambient term lost (Equation 8.2 missing from the sum of Equation 8.3)",
     [](scene::Scene& s) { s.light.ambient.reset(); }},
    {"the normal matrix skipped (normals used untransformed)", [](scene::Scene& s) { s.model.uses_normal_matrix = false; }},
    {"the light direction flipped", [](scene::Scene& s) { s.light.direction = -s.light.direction; }},
    {"normalize forgotten on the interpolated normal",
     [](scene::Scene& s) { s.model.normalize_interpolated_normal = false; }},
};

}  // namespace

std::optional<std::string> diagnose(const ProgramPlan& plan, const runner::FrameResult& frame,
                                    const reference::EvaluationOptions& exact_options,
                                    const reference::ToleranceImage& bounds, bool per_fragment) {
  std::optional<std::string> best;
  std::size_t best_beyond = 0;
  for (const auto& v : kVariants) {
    scene::Scene variant = plan.scene;
    v.apply(variant);
    const auto host = reference::host_matrices(variant);
    const auto image = reference::evaluate(variant, plan.request.mesh, host, exact_options);
    const Comparison c = compare_frame(frame, image, image, bounds, per_fragment);
    // A variant explains the image when nearly every pixel it predicts is within bound.
    if (c.coverage_mismatches == 0 && c.pixels.beyond_bound * 100 <= c.pixels_compared &&
        (!best || c.pixels.beyond_bound < best_beyond)) {
      best = v.description;
      best_beyond = c.pixels.beyond_bound;
    }
  }
  return best;
}

}  // namespace shadecheck::check
