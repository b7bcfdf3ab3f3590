// The plot of error against time, drawn pixel by pixel into report/png.h's Rgba8Image: no
// external process (gnuplot) and the same pixels on every machine. Log scales on both axes,
// one marker per point (colour: evaluation and precision; shape: backend; hollow: ported), the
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

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
};

// A 5x7 pixel font for the labels: lower-case letters (upper case drawn as lower), digits and
// a little punctuation; other characters draw as a box. Each glyph is scaled by `scale`.
void draw_text(Rgba8Image& image, int x, int y, std::string_view text, Colour colour,
               int scale = 2);
int text_width(std::string_view text, int scale = 2);
inline constexpr int kGlyphHeight = 7;

}  // namespace plot

}  // namespace shadecheck::tradeoff
