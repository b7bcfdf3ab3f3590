// Error against divisions: a straight line in log-log, and where it crosses one 8-bit step.
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "tradeoff/measure.h"
#include "tradeoff/report.h"

namespace shadecheck::tradeoff {

std::vector<SlopeFit> fit_slopes(const std::vector<Point>& points, ErrorMetric metric) {
  using Key = std::tuple<std::string, std::string, std::string, int, int, int>;
  std::map<Key, std::vector<const Point*>> series;
  for (const auto& p : points) {
    const auto& c = p.config;
    if (!p.measured || c.geometry != scene::Shape::Sphere || c.divisions <= 0) continue;
    series[{c.study, c.program, c.precision, static_cast<int>(c.backend), c.canvas,
            static_cast<int>(c.form)}]
        .push_back(&p);
  }
  std::vector<SlopeFit> fits;
  for (auto& [key, members] : series) {
    std::sort(members.begin(), members.end(), [](const Point* a, const Point* b) {
      return a->config.divisions < b->config.divisions;
    });
    SlopeFit f;
    f.series = members.front()->config;
    f.series.divisions = 0;
    f.metric = metric;
    // The fewest divisions from which every measured error stays under one step.
    for (auto it = members.rbegin(); it != members.rend() && error_of(**it, metric) < kOneStep;
         ++it)
      f.first_below_one_step = (*it)->config.divisions;
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    for (const Point* p : members) {
      const double e = error_of(*p, metric);
      if (!(e > 0.0) || !std::isfinite(e)) continue;  // log of 0 or inf says nothing
      const double x = std::log2(p->config.divisions), y = std::log2(e);
      sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y;
      ++f.points;
    }
    const double n = static_cast<double>(f.points);
    const double var_x = sxx - sx * sx / std::max(n, 1.0), var_y = syy - sy * sy / std::max(n, 1.0);
    const double cov = sxy - sx * sy / std::max(n, 1.0);
    if (f.points >= 3 && var_x > 0.0) {
      f.slope = cov / var_x;
      f.intercept = (sy - f.slope * sx) / n;
      f.r2 = var_y > 0.0 ? cov * cov / (var_x * var_y) : 1.0;
      fits.push_back(f);
    }
  }
  return fits;
}

void print_points(const std::vector<Point>& points, std::ostream& out) {
  out << fmt::format(
      "{:<30} {:<12} {:<7} {:<13} {:>4} {:>4} {:<10} {:>8} {:>7} {:>8} {:>9} {:>9} {:>9} {:>7} "
      "{:<7}\n",
      "program", "evaluation", "prec", "backend", "div", "px", "form", "ms", "spread", "cpu ms",
      "max err", "p99", "mean", ">=1/255", "verdict");
  for (const auto& p : points) {
    const auto& c = p.config;
    const std::string head =
        fmt::format("{:<30} {:<12} {:<7} {:<13} {:>4} {:>4} {:<10}", c.program,
                    evaluation_name(c.evaluation), c.precision, to_string(c.backend),
                    c.geometry == scene::Shape::Sphere ? std::to_string(c.divisions) : "-",
                    c.canvas, to_string(c.form));
    if (!p.measured) {
      out << head << "  not measured: " << p.failure << "\n";
      continue;
    }
    out << fmt::format(
        "{} {:>8.3f} {:>7.3f} {:>8.3f} {:>9.2e} {:>9.2e} {:>9.2e} {:>6.2f}% {:<7}{}\n", head,
        p.timing.median_ms, p.timing.spread_ms, p.timing.cpu_median_ms, p.error.max_abs,
        p.error.p99_abs, p.error.mean_abs, 100.0 * p.error.share_over_one_step,
        p.verdict.empty() ? "-" : p.verdict, p.on_front ? " front" : "");
  }
}

}  // namespace shadecheck::tradeoff
