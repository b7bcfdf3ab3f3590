// The sweep's outputs: JSON (and back, for `advise --results`), the Markdown report with its
// plots, the terminal table, and the slopes fitted to error against divisions.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/diagnostic.h"
#include "report/html_page.h"
#include "tradeoff/pareto.h"
#include "tradeoff/sweep.h"

namespace shadecheck::tradeoff {

// log2(error) = slope * log2(divisions) + intercept, least squares over one series of sphere
// points (same program, precision, backend, canvas, form): slope -2 is error proportional to
// the square of the facet size, 0 an error tessellation does not touch.
struct SlopeFit {
  Configuration series;  // divisions left at 0
  ErrorMetric metric = ErrorMetric::Max;
  double slope = 0.0;
  double intercept = 0.0;
  double r2 = 0.0;
  std::size_t points = 0;
  int first_below_one_step = 0;  // the fewest divisions whose error is under 1/255; 0: none
};
std::vector<SlopeFit> fit_slopes(const std::vector<Point>& points, ErrorMetric metric);

// {"machine", "backends", "points": [...], "fits": [...], "wall_seconds", "drawing_seconds",
// "measuring_seconds"}; each
// point has evaluation, precision, backend, geometry, divisions (null for the cube), canvas,
// program_form, spirv_opt (null, "off", "on"), the error, time and count figures, verdict,
// on_front.
nlohmann::json sweep_json(const SweepResult& result);

// The points of a sweep_json document, for advising without measuring again. nullopt, with
// the reason, when it is not one.
std::optional<std::vector<Point>> points_from_json(const nlohmann::json& doc, std::string& why_not);

// index.md (the table, the fits, one plot per picture) and results.json under dir, and the
// plots as tradeoff-<study>-<canvas>.png. The CLI passes the staging folder of write_output_dir
// (report/output_dir.h), which swaps the whole report in at once.
// The fronts and plots go by `cost` (the points' on_front marks are the caller's: mark_fronts).
bool write_report(const SweepResult& result, const std::filesystem::path& dir, Diagnostics& diags,
                  CostMetric cost = CostMetric::Wall, const PageContext& context = {});

// index.html: the fronts as SVG charts and the points as a table (report/html_page.h).
bool write_html_report(const SweepResult& result, const std::filesystem::path& dir,
                       Diagnostics& diags, CostMetric cost, const PageContext& context);

// The table for a terminal: one line per point.
void print_points(const std::vector<Point>& points, std::ostream& out);

}  // namespace shadecheck::tradeoff
