// The Pareto front of time against error, and the advice read off it: the cheapest
// configuration whose error is within a target.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tradeoff/sweep.h"

namespace shadecheck::tradeoff {

// Which error a front and an advice go by.
enum class ErrorMetric { Max, P99, Mean };
std::string_view to_string(ErrorMetric metric);  // "max", "p99", "mean"
std::optional<ErrorMetric> error_metric_from_string(std::string_view name);
double error_of(const Point& point, ErrorMetric metric);

// Which time a front and an advice go by: wall (the median frame, ms_per_frame; the default)
// or the CPU time of the same frames (cpu_ms_per_frame), which other work on the machine
// disturbs less.
enum class CostMetric { Wall, Cpu };
std::string_view to_string(CostMetric cost);  // "wall", "cpu"
std::optional<CostMetric> cost_metric_from_string(std::string_view name);
double cost_of(const Point& point, CostMetric cost);

// Points that can be compared: the same picture (study) at the same canvas size.
bool same_picture(const Configuration& a, const Configuration& b);

// Indices of the measured points among `candidates` (indices into `points`) that no other
// candidate beats on both time and error (ties on both keep the first), by ascending time.
std::vector<std::size_t> pareto_front(const std::vector<Point>& points,
                                      const std::vector<std::size_t>& candidates,
                                      ErrorMetric metric, CostMetric cost = CostMetric::Wall);

// Sets on_front on every point: the front of its study and canvas, by max error and `cost`.
void mark_fronts(std::vector<Point>& points, CostMetric cost = CostMetric::Wall);

// An accuracy target as given on the command line: "1" or "0.5" (8-bit steps; "1step",
// "2steps" too) or "0.002abs" (absolute colour error). nullopt, with the reason, for anything
// else, a negative or a non-finite value.
struct ErrorTarget {
  double absolute = 0.0;
  std::string text;  // as given, for messages
};
std::optional<ErrorTarget> parse_error_target(std::string_view text, std::string& why_not);

struct Advice {
  std::optional<std::size_t> chosen;  // into points; nothing when no point is within the target
  std::vector<std::size_t> front;     // the front it was chosen from, by ascending time
  std::string explanation;            // several lines: the answer, why, the front around it
};

// The cheapest measured point among `candidates` within `target` by `metric`, explained. It is
// on their front (a point within the target that another beats on time and error leaves that
// other within it too), with one exception: where the cheapest is a port and the program as
// written is within the timing spread of it, the program as written is advised.
Advice advise(const std::vector<Point>& points, const std::vector<std::size_t>& candidates,
              const ErrorTarget& target, ErrorMetric metric, CostMetric cost = CostMetric::Wall);

}  // namespace shadecheck::tradeoff
