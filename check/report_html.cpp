#include "check/report_html.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "check/fidelity.h"
#include "check/port_run.h"
#include "check/report_writer.h"
#include "report/atomic_file.h"
#include "report/render.h"

namespace shadecheck::check {

namespace {

// JSON has no infinity or NaN: an unbounded figure goes as a string the page prints as it is.
nlohmann::json number(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "NaN" : (v > 0 ? "inf" : "-inf");
}

double largest_bound(const Comparison& c) {
  return std::max({c.max_bound[0], c.max_bound[1], c.max_bound[2]});
}

nlohmann::json summary_table(const CheckResult& result) {
  const bool ports = std::any_of(result.runs.begin(), result.runs.end(),
                                 [](const ProgramRun& r) { return r.port.has_value(); });
  nlohmann::json columns = nlohmann::json::array({
      {{"key", "program"}, {"label", "program"}},
      {{"key", "backend"}, {"label", "backend"}},
      {{"key", "verdict"}, {"label", "verdict"}},
      {{"key", "pixels"}, {"label", "pixels"}},
      {{"key", "coverage"}, {"label", "coverage mismatches"}},
      {{"key", "beyond"}, {"label", "beyond bound"}},
      {{"key", "max_error"}, {"label", "max abs error"}},
      {{"key", "steps"}, {"label", "8-bit steps"}},
      {{"key", "max_bound"}, {"label", "max bound"}},
      {{"key", "frame_ms"}, {"label", "backend frame ms"}},
  });
  if (ports) columns.push_back({{"key", "port"}, {"label", "port target"}});
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : result.runs) {
    const auto& c = r.comparison;
    nlohmann::json row = {{"program", r.program},
                          {"backend", std::string(runner::to_string(r.backend))},
                          {"verdict", shown_verdict(r)},
                          {"pixels", c.pixels_compared},
                          {"coverage", c.coverage_mismatches},
                          {"beyond", c.pixels.beyond_bound + c.pixels.unbounded},
                          {"max_error", number(c.pixels.max_abs_error())},
                          {"steps", number(c.pixels.max_8bit_steps)},
                          {"max_bound", number(largest_bound(c))},
                          {"frame_ms", r.backend_frame_ms},
                          {"anchor", image_stem(r)}};
    if (ports) row["port"] = r.port ? std::string(validator::to_string(r.port->target)) : "";
    rows.push_back(std::move(row));
  }
  return {{"title", "Results"},   {"columns", columns},
          {"rows", rows},         {"filters", {"verdict", "backend"}},
          {"search", "program"},  {"search_keys", {"program"}},
          {"link_key", "program"}};
}

nlohmann::json run_paragraphs(const ProgramRun& r) {
  nlohmann::json out = nlohmann::json::array();
  if (!r.judgement.reason.empty()) out.push_back(r.judgement.reason);
  if (r.port) out.push_back(port_summary(r));
  if (r.baseline == "expected-fail")
    out.push_back(fmt::format("{}, as the baseline expects.", to_string(r.judgement.verdict)));
  if (r.baseline == "unexpected-pass")
    out.push_back("Passes, where the baseline expects a failure: update the baseline.");
  const std::string suspicious = r.judgement.verdict == Verdict::Pass ? suspicious_summary(r) : "";
  if (!suspicious.empty()) out.push_back("Suspicious: " + suspicious);
  const auto& c = r.comparison;
  out.push_back(fmt::format(
      "Fragment precision declared {}, evaluated by the backend as {}. {} pixels compared, {} "
      "coverage mismatches, {} beyond their bound; the largest error is {:.3g} ({:.2f} 8-bit "
      "steps), the largest bound {:.3g}.",
      r.declared_fragment_precision.empty() ? "(none)" : r.declared_fragment_precision,
      reference::to_string(r.fragment_model), c.pixels_compared, c.coverage_mismatches,
      c.pixels.beyond_bound, c.pixels.max_abs_error(), c.pixels.max_8bit_steps, largest_bound(c)));
  for (const auto& d : r.diagnostics.items()) out.push_back(format_diagnostic(d));
  return out;
}

}  // namespace

std::string shown_verdict(const ProgramRun& run) {
  return run.baseline.empty() ? std::string(to_string(run.judgement.verdict)) : run.baseline;
}

nlohmann::json backend_facts(const runner::BackendInfo& i) {
  return {{"backend", std::string(runner::to_string(i.kind))},
          {"renderer", i.renderer},
          {"GL version", i.version},
          {"GLSL", i.shading_language_version},
          {"subpixel bits", i.subpixel_bits},
          {"fragment mediump mantissa bits", i.fragment.mediump_mantissa_bits},
          {"fragment highp mantissa bits", i.fragment.highp_mantissa_bits},
          {"GLSL ES 3.00", i.compiles_es300 ? "compiles (" + i.es300_support + ")"
                                            : "does not compile (" + i.es300_support + ")"}};
}

nlohmann::json run_view(const ProgramRun& run, const std::string& id, const std::string& title,
                        const std::string& verdict, const nlohmann::json& paragraphs) {
  const auto& c = run.comparison;
  nlohmann::json view = {{"id", id},
                         {"title", title},
                         {"verdict", verdict},
                         {"paragraphs", paragraphs},
                         {"width", run.width},
                         {"height", run.height},
                         {"model", std::string(reference::to_string(run.fragment_model))}};
  if (!has_report_images(run)) return view;
  view["images"] = {{"backend", id + ".backend.png"},
                    {"reference", id + ".reference.png"},
                    {"error", id + ".error.png"}};
  view["pixels"] = id + ".pixels.js";
  view["heatmap_scale"] = heatmap_scale(run);
  view["max_bound"] = {number(c.max_bound[0]), number(c.max_bound[1]), number(c.max_bound[2]),
                       number(c.max_bound[3])};
  view["worst"] = {{"x", c.worst.x},
                   {"y", c.worst.y},
                   {"channel", c.worst.channel},
                   {"observed", number(c.worst.observed)},
                   {"exact", number(c.worst.exact)},
                   {"bound", number(c.worst.bound)}};
  return view;
}

void write_run_pixels(const ProgramRun& run, const std::string& id,
                      const std::filesystem::path& dir, Diagnostics& diags) {
  if (run.backend_rgba.empty()) return;
  std::string text = fmt::format("shadecheckPixels({}, {{\"width\": {}, \"height\": {},\n",
                                 nlohmann::json(id).dump(), run.width, run.height);
  text += "\"backend\": \"" + float_plane(run.backend_rgba) + "\",\n";
  text += "\"exact\": \"" + float_plane(run.reference_rgba) + "\",\n";
  text += "\"error\": \"" + float_plane(run.error) + "\"";
  // Each pixel's bound and the precision model's colour, where the judgement kept them.
  if (!run.bound_plane.empty()) text += ",\n\"bound\": \"" + run.bound_plane + "\"";
  if (!run.model_plane.empty()) text += ",\n\"model\": \"" + run.model_plane + "\"";
  text += "});\n";
  write_file_atomically(dir / (id + ".pixels.js"), text, diags);
}

void write_html_report(const CheckResult& result, const std::filesystem::path& dir,
                       const PageContext& context, Diagnostics& diags) {
  nlohmann::json data;
  data["kind"] = "check";
  std::size_t passed = 0;
  for (const auto& r : result.runs) passed += is_failure(r.judgement.verdict) ? 0 : 1;
  data["summary"] = {fmt::format(
      "{} of {} program runs do not fail; the check took {:.2f} s. Errors are |backend - exact| "
      "per channel, the exact answer being the reference evaluated in double; bounds are derived "
      "per pixel (docs/check.md).",
      passed, result.runs.size(), result.wall_seconds)};
  if (!result.diagnostics.empty()) {
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& d : result.diagnostics.items()) lines.push_back(format_diagnostic(d));
    data["summary"].push_back(
        fmt::format("Input diagnostics ({}): a program with an error was "
                    "not run.",
                    result.diagnostics.items().size()));
    for (auto& line : lines) data["summary"].push_back(line);
  }
  data["table"] = summary_table(result);
  data["runs_title"] = "Each run";
  data["runs"] = nlohmann::json::array();
  for (const auto& r : result.runs) {
    const auto id = image_stem(r);
    const std::string title =
        r.port ? fmt::format("{} ({} port) on {}", r.program, validator::to_string(r.port->target),
                             runner::to_string(r.backend))
               : fmt::format("{} on {}", r.program, runner::to_string(r.backend));
    data["runs"].push_back(run_view(r, id, title, shown_verdict(r), run_paragraphs(r)));
    write_run_pixels(r, id, dir, diags);
  }
  std::set<std::string> seen;
  data["context"]["backends"] = nlohmann::json::array();
  for (const auto& r : result.runs) {
    if (r.info && seen.insert(std::string(runner::to_string(r.backend))).second)
      data["context"]["backends"].push_back(backend_facts(*r.info));
  }
  data["context"]["facts"]["wall seconds"] = result.wall_seconds;
  if (!result.baseline_file.empty()) data["context"]["facts"]["baseline"] = result.baseline_file;
  if (result.shard)
    data["context"]["facts"]["shard"] =
        fmt::format("{}/{}", result.shard->shard.index, result.shard->shard.count);
  write_file_atomically(dir / "index.html",
                        html_page("shadecheck conformance report", data, context), diags);
}

}  // namespace shadecheck::check
