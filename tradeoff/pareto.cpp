#include "tradeoff/pareto.h"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "tradeoff/measure.h"

namespace shadecheck::tradeoff {

std::string_view to_string(ErrorMetric metric) {
  switch (metric) {
    case ErrorMetric::Max:
      return "max";
    case ErrorMetric::P99:
      return "p99";
    case ErrorMetric::Mean:
      return "mean";
  }
  return "max";
}

std::optional<ErrorMetric> error_metric_from_string(std::string_view name) {
  for (ErrorMetric m : {ErrorMetric::Max, ErrorMetric::P99, ErrorMetric::Mean})
    if (to_string(m) == name) return m;
  return std::nullopt;
}

double error_of(const Point& point, ErrorMetric metric) {
  switch (metric) {
    case ErrorMetric::Max:
      return point.error.max_abs;
    case ErrorMetric::P99:
      return point.error.p99_abs;
    case ErrorMetric::Mean:
      return point.error.mean_abs;
  }
  return point.error.max_abs;
}

std::string_view to_string(CostMetric cost) { return cost == CostMetric::Cpu ? "cpu" : "wall"; }

std::optional<CostMetric> cost_metric_from_string(std::string_view name) {
  if (name == "wall") return CostMetric::Wall;
  if (name == "cpu") return CostMetric::Cpu;
  return std::nullopt;
}

double cost_of(const Point& point, CostMetric cost) {
  return cost == CostMetric::Cpu ? point.timing.cpu_median_ms : point.timing.median_ms;
}

bool same_picture(const Configuration& a, const Configuration& b) {
  return a.study == b.study && a.canvas == b.canvas;
}

std::vector<std::size_t> pareto_front(const std::vector<Point>& points,
                                      const std::vector<std::size_t>& candidates,
                                      ErrorMetric metric, CostMetric cost) {
  std::vector<std::size_t> order;
  for (std::size_t i : candidates)
    if (points[i].measured) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double ta = cost_of(points[a], cost), tb = cost_of(points[b], cost);
    if (ta != tb) return ta < tb;
    return error_of(points[a], metric) < error_of(points[b], metric);
  });
  // In ascending time, a point is on the front when it is more accurate than every faster one.
  std::vector<std::size_t> front;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i : order) {
    const double e = error_of(points[i], metric);
    if (e < best) {
      front.push_back(i);
      best = e;
    }
  }
  return front;
}

void mark_fronts(std::vector<Point>& points, CostMetric cost) {
  std::map<std::tuple<std::string, int>, std::vector<std::size_t>> pictures;
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i].on_front = false;
    pictures[{points[i].config.study, points[i].config.canvas}].push_back(i);
  }
  for (const auto& [key, members] : pictures)
    for (std::size_t i : pareto_front(points, members, ErrorMetric::Max, cost))
      points[i].on_front = true;
}

std::optional<ErrorTarget> parse_error_target(std::string_view text, std::string& why_not) {
  std::string_view number = text;
  bool absolute = false;
  for (std::string_view suffix : {"abs", "steps", "step"}) {
    if (number.size() > suffix.size() && number.ends_with(suffix)) {
      absolute = suffix == "abs";
      number.remove_suffix(suffix.size());
      break;
    }
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (number.empty() || ec != std::errc{} || end != number.data() + number.size()) {
    why_not = fmt::format(
        "'{}' is not an error target: give 8-bit steps (1, 0.5, 2steps) or an absolute "
        "colour error with the suffix abs (0.002abs)",
        text);
    return std::nullopt;
  }
  if (!std::isfinite(value) || value < 0.0) {
    why_not =
        fmt::format("'{}' is not an error target: it must be a finite number, 0 or more", text);
    return std::nullopt;
  }
  return ErrorTarget{absolute ? value : value * kOneStep, std::string(text)};
}

namespace {

std::string figures(const Point& p, ErrorMetric metric) {
  const double e = error_of(p, metric);
  return fmt::format(
      "{:.3f} ms per frame (spread {:.3f}; CPU {:.3f}), {} error {:.3g} ({:.2f} steps); max "
      "{:.3g}, "
      "p99 {:.3g}, mean {:.3g}, {:.2f}% of pixels off by a step or more",
      p.timing.median_ms, p.timing.spread_ms, p.timing.cpu_median_ms, to_string(metric), e,
      e / kOneStep, p.error.max_abs, p.error.p99_abs, p.error.mean_abs,
      100.0 * p.error.share_over_one_step);
}

std::string front_line(const Point& p, ErrorMetric metric, CostMetric cost, double target,
                       bool chosen) {
  const double e = error_of(p, metric);
  return fmt::format("  {} {:>9.3f} {:>11.3g} {:>7.2f}  {}{}\n", chosen ? "*" : " ",
                     cost_of(p, cost), e, e / kOneStep, describe(p.config),
                     e <= target ? "" : "  (over the target)");
}

}  // namespace

Advice advise(const std::vector<Point>& points, const std::vector<std::size_t>& candidates,
              const ErrorTarget& target, ErrorMetric metric, CostMetric cost) {
  Advice advice;
  advice.front = pareto_front(points, candidates, metric, cost);
  std::size_t measured = 0;
  for (std::size_t i : candidates) measured += points[i].measured ? 1 : 0;
  const std::string limit =
      fmt::format("{} error <= {:.3g} ({})", to_string(metric), target.absolute, target.text);
  if (advice.front.empty()) {
    advice.explanation = "no configuration was measured, so there is nothing to advise\n";
    return advice;
  }
  for (std::size_t i : advice.front) {
    if (error_of(points[i], metric) <= target.absolute) {
      advice.chosen = i;
      break;
    }
  }
  std::string note;
  if (advice.chosen) {
    // A port is worth advising only when it is faster than the program as written by more than
    // the frames' own spread; within it, the difference is the machine's noise.
    const Point& best = points[*advice.chosen];
    for (std::size_t i : candidates) {
      const Point& p = points[i];
      Configuration as_written = best.config;
      as_written.form = ProgramForm::Source;
      if (best.config.form == ProgramForm::Source || !p.measured ||
          p.config.form != ProgramForm::Source || describe(p.config) != describe(as_written) ||
          p.config.study != best.config.study || error_of(p, metric) > target.absolute)
        continue;
      const double spread = cost == CostMetric::Cpu
                                ? std::max(best.timing.cpu_spread_ms, p.timing.cpu_spread_ms)
                                : std::max(best.timing.spread_ms, p.timing.spread_ms);
      if (cost_of(p, cost) <= cost_of(best, cost) + spread) {
        note = fmt::format(
            "  (its port, {}, measured {:.3f} ms faster: within the timing spread of {:.3f} ms, so "
            "the program as written is advised)\n",
            to_string(best.config.form), cost_of(p, cost) - cost_of(best, cost), spread);
        advice.chosen = i;
      }
      break;
    }
  }
  const Configuration& picture = points[advice.front.front()].config;
  std::string out;
  if (!advice.chosen) {
    const Point& best = points[advice.front.back()];
    out += fmt::format(
        "no configuration of {} at {} px reaches {}: the most accurate measured is {}, with {}\n",
        picture.study, picture.canvas, limit, describe(best.config), figures(best, metric));
  } else {
    const Point& p = points[*advice.chosen];
    out += fmt::format("cheapest within {}: {}\n  {}\n{}", limit, describe(p.config),
                       figures(p, metric), note);
    const auto found = std::find(advice.front.begin(), advice.front.end(), *advice.chosen);
    // A program as written chosen over its port may sit just off the front: count from the port.
    const auto at = (found != advice.front.end()
                         ? found
                         : std::find_if(advice.front.begin(), advice.front.end(),
                                        [&](std::size_t i) {
                                          return error_of(points[i], metric) <= target.absolute;
                                        })) -
                    advice.front.begin();
    out += fmt::format(
        "why: of the {} configurations measured for {} at {} px, {} are on the front (no other is "
        "both faster and more accurate); ",
        measured, picture.study, picture.canvas, advice.front.size());
    if (at == 0) {
      out += "it is the fastest of them all, and within the target\n";
    } else {
      const Point& faster = points[advice.front[static_cast<std::size_t>(at - 1)]];
      out += fmt::format(
          "{} on it miss{} the target, the nearest by {:.2f} steps ({})\n",
          at == 1 ? "the one faster" : fmt::format("the {} faster", at), at == 1 ? "es" : "",
          (error_of(faster, metric) - target.absolute) / kOneStep, describe(faster.config));
    }
  }
  out += fmt::format(
      "the front ({} error against {} time; * the answer):\n    {:>9} {:>11} {:>7}  "
      "configuration\n",
      to_string(metric), to_string(cost), cost == CostMetric::Cpu ? "cpu ms" : "ms/frame", "error",
      "steps");
  std::ptrdiff_t centre = static_cast<std::ptrdiff_t>(advice.front.size()) - 1;
  for (std::size_t k = 0; k < advice.front.size(); ++k)
    if (error_of(points[advice.front[k]], metric) <= target.absolute) {
      centre = static_cast<std::ptrdiff_t>(k);
      break;
    }
  const std::ptrdiff_t from = std::max<std::ptrdiff_t>(0, centre - 4);
  const std::ptrdiff_t to =
      std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(advice.front.size()), centre + 5);
  if (from > 0) out += fmt::format("    ... {} faster\n", from);
  for (std::ptrdiff_t k = from; k < to; ++k) {
    const std::size_t i = advice.front[static_cast<std::size_t>(k)];
    out +=
        front_line(points[i], metric, cost, target.absolute, advice.chosen && i == *advice.chosen);
  }
  if (to < static_cast<std::ptrdiff_t>(advice.front.size()))
    out += fmt::format("    ... {} slower and more accurate\n",
                       static_cast<std::ptrdiff_t>(advice.front.size()) - to);
  if (advice.chosen &&
      std::find(advice.front.begin(), advice.front.end(), *advice.chosen) == advice.front.end())
    out += "  and, advised in place of its port on the front:\n" +
           front_line(points[*advice.chosen], metric, cost, target.absolute, true);
  advice.explanation = out;
  return advice;
}

}  // namespace shadecheck::tradeoff
