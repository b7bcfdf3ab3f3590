// The study as JSON (docs/extremes.md lists every field).
#include <cmath>
#include <map>

#include "check/verdict.h"
#include "extremes/study.h"
#include "report/json_number.h"
#include "report/render.h"

namespace shadecheck::extremes {

namespace {

using nlohmann::json;

using report::json_number;

json figures_json(const ErrorFigures& f) {
  return {{"pixels_compared", f.compared},
          {"nonfinite_pixels", f.nonfinite},
          {"pixels_without_stable_value", f.no_value},
          {"visibly_different", f.visibly_different},
          {"max_abs_error", json_number(f.max_abs_error)},
          {"mean_abs_error", json_number(f.mean_abs_error)}};
}

json backend_json(const BackendOutcome& b) {
  const PixelCensus& c = b.census;
  json j = {
      {"backend", runner::to_string(b.backend)},
      {"ran", b.ran},
      {"verdict", to_string(b.verdict)},
      {"check_verdict", b.ran ? json(check::to_string(b.run.judgement.verdict)) : json(nullptr)},
      {"pixels_compared", c.compared},
      {"coverage_mismatches", c.coverage_mismatches},
      {"defined_pixels", c.defined},
      {"beyond_bound", c.beyond_bound},
      {"undefined_pixels",
       {{"no_value", c.no_value},
        {"vacuous_bound", c.vacuous_bound},
        {"depth_tie", c.depth_tie},
        {"unstable_reference", c.unstable},
        {"differing", c.undefined_differing}}},
      {"nan_pixels", c.nan},
      {"inf_pixels", c.inf},
      {"above_one_pixels", c.above_one},
      {"below_zero_pixels", c.below_zero},
      {"max_abs_error", json_number(c.max_error)},
      {"max_abs_error_defined", json_number(c.max_error_defined)},
      {"max_bound_defined", json_number(c.max_bound_defined)},
      {"vs_stable_reference", figures_json(b.vs_stable)}};
  if (!b.ran) j["why_not"] = b.why_not;
  if (c.beyond_bound > 0) {
    j["worst"] = {{"x", c.worst.x},
                  {"y", c.worst.y},
                  {"channel", c.worst.channel},
                  {"observed", json_number(c.worst.observed)},
                  {"exact", json_number(c.worst.exact)},
                  {"bound", json_number(c.worst.bound)}};
  }
  if (b.run.info) j["renderer"] = b.run.info->renderer;
  return j;
}

json reference_json(const ReferenceStability& r) {
  return {{"stable_reference", "double, normal matrix in the cofactor form"},
          {"pixels_compared", r.compared},
          {"unstable_pixels", r.unstable},
          {"exact_nonfinite_pixels", r.exact_nonfinite},
          {"stable_nonfinite_pixels", r.stable_nonfinite},
          {"max_form_difference", json_number(r.max_form_difference)},
          {"max_frame_difference", json_number(r.max_frame_difference)},
          {"fp32_drift", figures_json(r.fp32_drift)},
          {"fp16_drift", figures_json(r.fp16_drift)}};
}

json program_json(const ProgramResult& p) {
  json backends = json::array();
  for (const auto& b : p.backends) backends.push_back(backend_json(b));
  json j = {{"scene", p.scene_file},
            {"prepared", p.prepared},
            {"fragment_precision", p.declared_fragment_precision},
            {"backends", backends},
            {"reference", reference_json(p.reference)}};
  if (!p.prepared) j["why_not"] = p.why_not;
  return j;
}

}  // namespace

nlohmann::json study_json(const StudyResult& result) {
  json cases = json::array();
  std::map<std::string, int> counts{
      {"conforms", 0}, {"undefined", 0}, {"finding", 0}, {"reference-unstable", 0}};
  for (const auto& c : result.cases) {
    ++counts[std::string(to_string(c.verdict))];
    json j = {{"name", c.spec.name},
              {"covers", c.spec.covers},
              {"verdict", to_string(c.verdict)},
              {"reason", c.reason},
              {"rule", c.spec.rule.empty() ? json(nullptr) : json(c.spec.rule)}};
    j.update(program_json(c.original));
    if (c.robust) {
      json r = program_json(*c.robust);
      r["change"] = c.spec.robust->change;
      r["host"] = to_string(c.spec.robust->host);
      r["verdict"] = c.robust_verdict ? json(to_string(*c.robust_verdict)) : json(nullptr);
      r["summary"] = c.robust_summary;
      j["robust"] = r;
    } else {
      j["robust"] = nullptr;
    }
    cases.push_back(j);
  }
  json runs_on = json::array();
  for (const auto& info : result.runs_on) {
    runs_on.push_back({{"backend", runner::to_string(info.kind)},
                       {"renderer", info.renderer},
                       {"version", info.version}});
  }
  json summary = {{"cases", result.cases.size()}, {"wall_seconds", result.wall_seconds}};
  for (const auto& [verdict, n] : counts) summary[verdict] = n;
  return {{"cases", cases},
          {"summary", summary},
          {"runs_on", runs_on},
          {"diagnostics", to_json(result.diagnostics, 0)["diagnostics"]}};
}

}  // namespace shadecheck::extremes
