// The Markdown report: per picture its plot, its front and all its points; then the fits.
#include <map>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "report/atomic_file.h"
#include "report/png.h"
#include "report/render.h"
#include "tradeoff/measure.h"
#include "tradeoff/plot.h"
#include "tradeoff/report.h"

namespace shadecheck::tradeoff {

namespace {

std::string row(const Point& p) {
  const auto& c = p.config;
  const std::string head = fmt::format(
      "| {} | {} | {} | {} | {} | {} |", evaluation_name(c.evaluation), c.precision,
      to_string(c.backend), c.geometry == scene::Shape::Sphere ? std::to_string(c.divisions) : "-",
      to_string(c.form), p.vertices);
  if (!p.measured) return head + fmt::format(" not measured: {} | | | | | | | | |\n", p.failure);
  return head +
         fmt::format(
             " {} | {:.3f} | {:.3f} | {:.3f} | {:.3g} | {:.3g} | {:.3g} | {:.2f}% | {} | {} |\n",
             p.fragments, p.timing.median_ms, p.timing.spread_ms, p.timing.cpu_median_ms,
             p.error.max_abs, p.error.p99_abs, p.error.mean_abs,
             100.0 * p.error.share_over_one_step, p.verdict.empty() ? "-" : p.verdict,
             p.on_front ? "**front**" : "");
}

constexpr std::string_view kTableHead =
    "| evaluation | precision | backend | divisions | form | vertices | fragments | ms/frame | "
    "spread | CPU ms "
    "| max error | p99 | mean | >= 1 step | check | |\n"
    "|---|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n";

std::string file_name(const std::string& study, int canvas) {
  return fmt::format("tradeoff-{}-{}.png", study, canvas);
}

}  // namespace

bool write_report(const SweepResult& result, const std::filesystem::path& dir, Diagnostics& diags,
                  CostMetric cost, const PageContext& context) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    diags.error(dir.string(), 0, 0, "output",
                "cannot create the report directory: " + ec.message());
    return false;
  }
  std::ostringstream md;
  md << "# shadecheck tradeoff\n\n";
  md << fmt::format(
      "Measured on {} in {:.1f} s. Error is per pixel the largest of |frame - exact| over R, G and "
      "B, "
      "against the exact picture at the same size (the analytic sphere; the cube lit per fragment "
      "in "
      "double), over the pixels both cover. Time is the median of the timed frames (clear, draw, "
      "glFinish) after one warm-up frame; the spread is their interquartile range; CPU ms is the "
      "median "
      "CPU time of the same frames (every thread of the driver). \"check\" is the "
      "conformance verdict against the reference of the mesh drawn. The front is by max error "
      "against {} "
      "time.\n\n",
      result.machine, result.wall_seconds, cost == CostMetric::Cpu ? "CPU" : "wall");
  md << "| backend | renderer | fragment mediump mantissa bits |\n|---|---|---:|\n";
  for (const auto& b : result.backends)
    md << fmt::format("| {} | {} | {} |\n", to_string(b.backend), b.info.renderer,
                      b.info.fragment.mediump_mantissa_bits);
  md << "\n";

  std::map<std::tuple<std::string, int>, std::vector<std::size_t>> pictures;
  for (std::size_t i = 0; i < result.points.size(); ++i)
    pictures[{result.points[i].config.study, result.points[i].config.canvas}].push_back(i);
  bool ok = true;
  for (const auto& [key, members] : pictures) {
    const auto& [study, canvas] = key;
    md << fmt::format("## {} at {} px\n\n", study, canvas);
    const std::string png = file_name(study, canvas);
    ok = write_png(dir / png, tradeoff_plot(result.points, members, ErrorMetric::Max, cost),
                   diags) &&
         ok;
    md << fmt::format("![{} at {} px: max error against {} ms per frame]({})\n\n", study, canvas,
                      cost == CostMetric::Cpu ? "CPU" : "wall", png);
    md << "Colour: blue per-vertex, orange per-fragment mediump, green per-fragment highp. Shape: "
          "square llvmpipe, "
          "circle softpipe, triangle llvmpipe-fp32; hollow: ported through SPIR-V. Ringed and "
          "joined: the Pareto "
          "front. Dashed red: one 8-bit step (1/255).\n\n";
    md << "The front, fastest first:\n\n" << kTableHead;
    for (std::size_t i : pareto_front(result.points, members, ErrorMetric::Max, cost))
      md << row(result.points[i]);
    md << "\nEvery point:\n\n" << kTableHead;
    for (std::size_t i : members) md << row(result.points[i]);
    md << "\n";
  }

  md << "## Error against divisions\n\nlog2(error) fitted to a line in log2(divisions), per series "
        "of sphere "
        "points; \"under one step from\" is the fewest divisions from which every measured error "
        "is under 1/255.\n\n"
        "| program | precision | backend | canvas | form | metric | slope | r2 | under one step "
        "from |\n"
        "|---|---|---|---:|---|---|---:|---:|---:|\n";
  for (ErrorMetric m : {ErrorMetric::Max, ErrorMetric::P99, ErrorMetric::Mean})
    for (const auto& f : fit_slopes(result.points, m))
      md << fmt::format(
          "| {} | {} | {} | {} | {} | {} | {:+.2f} | {:.2f} | {} |\n", f.series.program,
          f.series.precision, to_string(f.series.backend), f.series.canvas,
          to_string(f.series.form), to_string(m), f.slope, f.r2,
          f.first_below_one_step > 0 ? std::to_string(f.first_below_one_step) : "never");
  ok = write_file_atomically(dir / "index.md", md.str(), diags) && ok;
  ok = write_html_report(result, dir, diags, cost, context) && ok;
  ok =
      write_file_atomically(dir / "results.json", dump_json(sweep_json(result), 2) + "\n", diags) &&
      ok;
  return ok;
}

}  // namespace shadecheck::tradeoff
