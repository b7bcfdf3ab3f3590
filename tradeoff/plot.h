// The plot of error against time, drawn with cairo into report/png.h's Rgba8Image: no external
// process, text in a real font (DejaVu Sans through fontconfig). Log scales on both axes, one
// marker per point (colour: evaluation and precision; shape: backend; hollow: ported), the
// Pareto front as a line through ringed points, the one-step line, and a legend.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "report/png.h"
#include "tradeoff/pareto.h"
#include "tradeoff/sweep.h"

namespace shadecheck::tradeoff {

// The points `members` (one picture: study and canvas) of `points`.
Rgba8Image tradeoff_plot(const std::vector<Point>& points, const std::vector<std::size_t>& members,
                         ErrorMetric metric, CostMetric cost = CostMetric::Wall);

namespace plot {

// The labels' font: its family, its size in pixels, and the height of the box a label is placed
// by (from its top to its baseline and the descent below).
inline constexpr const char* kFontFamily = "DejaVu Sans";
inline constexpr double kLabelSize = 15.0;
inline constexpr int kLabelHeight = 18;

// How wide `text` is, in pixels, in the labels' font.
int text_width(std::string_view text);

}  // namespace plot

}  // namespace shadecheck::tradeoff
