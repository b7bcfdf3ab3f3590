// From the census to a verdict and a reason a person can check against the numbers.
//
// A backend's verdict: "finding" when it did not run, when coverage differs, or when a defined
// pixel is beyond its derived bound; else "undefined" when some pixel has no defined result
// (exact NaN or infinity, a bound wider than the colour range, a depth near-tie, an unstable
// reference) and the backend's value there differs visibly or is not finite; else "conforms".
// A case's verdict: "finding" if any backend's is; else "reference-unstable" if the reference
// disagrees with itself anywhere; else "undefined" if any backend's is; else "conforms".
#include <string>
#include <vector>

#include <fmt/format.h>

#include "extremes/study.h"

namespace shadecheck::extremes {

namespace {

constexpr const char* kChannels[] = {"red", "green", "blue", "alpha"};

std::string join(const std::vector<std::string>& parts, std::string_view separator) {
  std::string out;
  for (const auto& p : parts) {
    if (p.empty()) continue;
    if (!out.empty()) out += separator;
    out += p;
  }
  return out;
}

std::string undefined_causes(const PixelCensus& c) {
  std::vector<std::string> causes;
  if (c.no_value)
    causes.push_back(fmt::format("{} where the exact result is NaN or infinite", c.no_value));
  if (c.vacuous_bound)
    causes.push_back(
        fmt::format("{} whose bound is infinite or wider than the colour range", c.vacuous_bound));
  if (c.depth_tie)
    causes.push_back(fmt::format(
        "{} whose depth order the spec's 16-bit depth minimum does not fix", c.depth_tie));
  if (c.unstable) causes.push_back(fmt::format("{} where the reference is unstable", c.unstable));
  return join(causes, ", ");
}

std::string output_counts(const PixelCensus& c) {
  std::vector<std::string> parts;
  if (c.nan) parts.push_back(fmt::format("NaN in {} pixels", c.nan));
  if (c.inf) parts.push_back(fmt::format("infinity in {}", c.inf));
  if (c.above_one) parts.push_back(fmt::format("{} above 1", c.above_one));
  if (c.below_zero) parts.push_back(fmt::format("{} below 0", c.below_zero));
  return join(parts, ", ");
}

std::string backend_summary(const BackendOutcome& b) {
  const std::string name(runner::to_string(b.backend));
  const PixelCensus& c = b.census;
  if (!b.ran) return fmt::format("{} did not run it ({})", name, b.why_not);
  const std::string counts = output_counts(c);
  const std::string tail = counts.empty() ? "" : "; " + counts;
  switch (b.verdict) {
    case Verdict::Finding: {
      std::vector<std::string> parts;
      if (c.coverage_mismatches) {
        parts.push_back(fmt::format(
            "{} pixels covered in only one of backend and reference (the first at ({}, {}), "
            "covered by the {})",
            c.coverage_mismatches, c.mismatch_x, c.mismatch_y,
            c.mismatch_backend_covered ? "backend" : "reference"));
      }
      if (c.beyond_bound) {
        const auto& w = c.worst;
        parts.push_back(
            fmt::format("{} of {} defined pixels beyond the derived bound, the worst at ({}, {}) "
                        "{}: {:.6g} against exact {:.6g}, bound {:.3g}",
                        c.beyond_bound, c.defined, w.x, w.y, kChannels[w.channel], w.observed,
                        w.exact, w.bound));
      }
      return fmt::format("{}: {}{}", name, join(parts, "; "), tail);
    }
    case Verdict::Undefined: {
      const std::size_t undefined = c.no_value + c.vacuous_bound + c.depth_tie + c.unstable;
      std::string finite;
      if (c.no_value)
        finite =
            fmt::format("; the backend gave a finite colour at {} of the {} without an exact value",
                        c.no_value_backend_finite, c.no_value);
      return fmt::format(
          "{}: {} of {} pixels have no defined result ({}), {} of them differ visibly or are not "
          "finite{}; max error where both are finite {:.3g}{}",
          name, undefined, c.compared + c.depth_tie, undefined_causes(c), c.undefined_differing,
          finite, c.max_error, tail);
    }
    case Verdict::Conforms:
    case Verdict::ReferenceUnstable:
      break;
  }
  // Pixels the bound does not constrain can still conform: say how many, so "within the bound"
  // is not read as covering them.
  const std::size_t unconstrained = c.no_value + c.vacuous_bound + c.depth_tie + c.unstable;
  const std::string rest = unconstrained == 0
                               ? ""
                               : fmt::format(
                                     "; the other {} have no defined result ({}) and agree with "
                                     "the exact value to within half an "
                                     "8-bit step",
                                     unconstrained, undefined_causes(c));
  return fmt::format(
      "{}: {} pixels, max error {:.3g} within the derived bound (largest {:.3g}) at the {} "
      "defined{}{}",
      name, c.compared, c.max_error_defined, c.max_bound_defined, c.defined, rest, tail);
}

std::string figures_text(const ErrorFigures& f) {
  std::string s = fmt::format("max {:.3g}, mean {:.3g}, {} of {} pixels visibly off",
                              f.max_abs_error, f.mean_abs_error, f.visibly_different, f.compared);
  if (f.nonfinite) s += fmt::format(", NaN or infinite in {}", f.nonfinite);
  if (f.no_value) s += fmt::format(", {} pixels without a stable value", f.no_value);
  return s;
}

std::string reference_summary(const ReferenceStability& r) {
  return fmt::format(
      "inverse transpose and cofactor normal matrix (double) differ by up to {:.3g}, {} pixels not "
      "finite in the "
      "first and {} in the second; world and camera-relative coordinates by up to {:.3g}; fp32 "
      "drifts {} from the "
      "stable reference, fp16 {}",
      r.max_form_difference, r.exact_nonfinite, r.stable_nonfinite, r.max_frame_difference,
      figures_text(r.fp32_drift), figures_text(r.fp16_drift));
}

Verdict program_verdict(const ProgramResult& p) {
  if (!p.prepared || p.backends.empty()) return Verdict::Finding;
  bool undefined = false;
  for (const auto& b : p.backends) {
    if (b.verdict == Verdict::Finding) return Verdict::Finding;
    undefined = undefined || b.verdict == Verdict::Undefined;
  }
  if (p.reference.unstable > 0) return Verdict::ReferenceUnstable;
  return undefined ? Verdict::Undefined : Verdict::Conforms;
}

std::string robust_summary(const CaseResult& c) {
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < c.original.backends.size(); ++i) {
    const auto& before = c.original.backends[i];
    const BackendOutcome* after = nullptr;
    for (const auto& b : c.robust->backends) {
      if (b.backend == before.backend) after = &b;
    }
    if (!after || !before.ran || !after->ran) continue;
    parts.push_back(fmt::format("{} {} before, {} after", runner::to_string(before.backend),
                                figures_text(before.vs_stable), figures_text(after->vs_stable)));
  }
  return fmt::format(
      "robust change: {} Measured against each program's stable reference: {}; the variant {}.",
      c.spec.robust->change.empty() ? "" : c.spec.robust->change + ".", join(parts, "; "),
      c.robust_verdict ? to_string(*c.robust_verdict) : "did not run");
}

}  // namespace

Verdict backend_verdict(const BackendOutcome& b) {
  if (!b.ran) return Verdict::Finding;
  const PixelCensus& c = b.census;
  if (c.coverage_mismatches > 0 || c.beyond_bound > 0) return Verdict::Finding;
  if (c.undefined_differing > 0) return Verdict::Undefined;
  return Verdict::Conforms;
}

void judge_case(CaseResult& c) {
  c.verdict = program_verdict(c.original);
  if (c.robust && c.robust->prepared) c.robust_verdict = program_verdict(*c.robust);
  std::vector<std::string> backends;
  for (const auto& b : c.original.backends) {
    if (c.verdict != Verdict::Finding || b.verdict == Verdict::Finding)
      backends.push_back(backend_summary(b));
  }
  const std::string rule = c.spec.rule.empty() ? "" : c.spec.rule + ".";
  switch (c.verdict) {
    case Verdict::Finding:
      c.reason = c.original.prepared ? join(backends, "; ") + "." : c.original.why_not;
      if (c.original.prepared && c.original.backends.empty()) c.reason = "no backend ran it.";
      break;
    case Verdict::ReferenceUnstable:
      c.reason = fmt::format("The double reference is unstable at {} of {} pixels: {}. {} {}.",
                             c.original.reference.unstable, c.original.reference.compared,
                             reference_summary(c.original.reference), rule, join(backends, "; "));
      break;
    case Verdict::Undefined:
      c.reason = fmt::format(
          "{} {}.", rule.empty() ? "The derived bound leaves these pixels unconstrained." : rule,
          join(backends, "; "));
      break;
    case Verdict::Conforms:
      c.reason = join(backends, "; ") + ".";
      break;
  }
  if (c.robust)
    c.robust_summary =
        c.robust->prepared ? robust_summary(c) : "robust variant: " + c.robust->why_not;
}

}  // namespace shadecheck::extremes
