// The sweep's index.html: per picture its Pareto front as an SVG chart that page.js draws, and
// every point in a table that sorts and filters.
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "report/atomic_file.h"
#include "report/html_page.h"
#include "tradeoff/report.h"

namespace shadecheck::tradeoff {

namespace {

nlohmann::json point_view(const Point& p, CostMetric cost) {
  const auto& c = p.config;
  const double ms = cost == CostMetric::Cpu ? p.timing.cpu_median_ms : p.timing.median_ms;
  return {{"label", describe(c)},
          {"series", fmt::format("{} {}, {}", evaluation_name(c.evaluation), c.precision,
                                 to_string(c.backend))},
          {"measured", p.measured},
          {"ms", ms},
          {"error", p.error.max_abs},
          {"on_front", p.on_front}};
}

nlohmann::json point_row(const Point& p, std::size_t index, CostMetric cost) {
  const auto& c = p.config;
  return {{"index", index},
          {"program", c.program},
          {"evaluation", std::string(evaluation_name(c.evaluation))},
          {"precision", c.precision},
          {"backend", std::string(to_string(c.backend))},
          {"divisions", c.geometry == scene::Shape::Sphere ? nlohmann::json(c.divisions) : "-"},
          {"canvas", c.canvas},
          {"form", std::string(to_string(c.form))},
          {"ms", cost == CostMetric::Cpu ? p.timing.cpu_median_ms : p.timing.median_ms},
          {"max_error", p.error.max_abs},
          {"p99", p.error.p99_abs},
          {"verdict", p.measured ? (p.verdict.empty() ? "-" : p.verdict) : "not measured"},
          {"front", p.on_front ? "front" : ""}};
}

}  // namespace

bool write_html_report(const SweepResult& result, const std::filesystem::path& dir,
                       Diagnostics& diags, CostMetric cost, const PageContext& context) {
  nlohmann::json data;
  data["kind"] = "tradeoff";
  const std::string cost_name = cost == CostMetric::Cpu ? "CPU" : "wall";
  data["summary"] = {fmt::format(
      "Measured on {} in {:.1f} s. Error is per pixel the largest of |frame - exact| over R, G "
      "and B against the exact picture at the same size; time is the median {} time of the "
      "timed frames. The front is by max error against {} time; hover a marker for its "
      "configuration.",
      result.machine, result.wall_seconds, cost_name, cost_name)};
  data["points"] = nlohmann::json::array();
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < result.points.size(); ++i) {
    data["points"].push_back(point_view(result.points[i], cost));
    rows.push_back(point_row(result.points[i], i, cost));
  }
  std::map<std::tuple<std::string, int>, std::vector<std::size_t>> pictures;
  for (std::size_t i = 0; i < result.points.size(); ++i)
    pictures[{result.points[i].config.study, result.points[i].config.canvas}].push_back(i);
  data["charts"] = nlohmann::json::array();
  for (const auto& [key, members] : pictures) {
    data["charts"].push_back(
        {{"title", fmt::format("{} at {} px", std::get<0>(key), std::get<1>(key))},
         {"members", members},
         {"cost_label", fmt::format("{} ms per frame (log)", cost_name)},
         {"error_label", "max error (log)"}});
  }
  nlohmann::json columns = nlohmann::json::array();
  for (const auto& [k, label] :
       std::vector<std::pair<std::string, std::string>>{{"program", "program"},
                                                        {"evaluation", "evaluation"},
                                                        {"precision", "precision"},
                                                        {"backend", "backend"},
                                                        {"divisions", "divisions"},
                                                        {"canvas", "canvas"},
                                                        {"form", "form"},
                                                        {"ms", cost_name + " ms/frame"},
                                                        {"max_error", "max error"},
                                                        {"p99", "p99 error"},
                                                        {"verdict", "check"},
                                                        {"front", "front"}})
    columns.push_back({{"key", k}, {"label", label}});
  data["table"] = {{"title", "Every point"},
                   {"columns", columns},
                   {"rows", rows},
                   {"filters", {"verdict", "backend", "program"}},
                   {"search", "configuration"},
                   {"search_keys", {"program", "evaluation", "precision", "form"}}};
  data["context"]["backends"] = nlohmann::json::array();
  for (const auto& b : result.backends) {
    data["context"]["backends"].push_back(
        {{"backend", std::string(to_string(b.backend))},
         {"renderer", b.info.renderer},
         {"GL version", b.info.version},
         {"fragment mediump mantissa bits", b.info.fragment.mediump_mantissa_bits},
         {"fragment highp mantissa bits", b.info.fragment.highp_mantissa_bits}});
  }
  data["context"]["facts"]["machine"] = result.machine;
  data["context"]["facts"]["wall seconds"] = result.wall_seconds;
  return write_file_atomically(dir / "index.html", html_page("shadecheck tradeoff", data, context),
                               diags);
}

}  // namespace shadecheck::tradeoff
