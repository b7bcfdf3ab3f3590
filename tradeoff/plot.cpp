#include "tradeoff/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "tradeoff/measure.h"

namespace shadecheck::tradeoff {

namespace {

using plot::Colour;
using plot::draw_text;

constexpr int kWidth = 960, kHeight = 620;
constexpr int kLeft = 96, kRight = 300, kTop = 40, kBottom = 70;  // margins; the legend sits right
constexpr Colour kBlack{0, 0, 0}, kGrid{225, 225, 225}, kGrey{120, 120, 120}, kStep{200, 40, 40};

// Series colours (evaluation and precision), from the usual colour-blind-safe palette.
Colour series_colour(const Configuration& c) {
  if (c.evaluation == scene::Evaluation::PerVertex) return {31, 119, 180};
  return c.precision == "highp" ? Colour{44, 160, 44} : Colour{255, 127, 14};
}

class Canvas {
 public:
  Canvas() {
    image_.width = kWidth;
    image_.height = kHeight;
    image_.pixels.assign(static_cast<std::size_t>(kWidth) * kHeight * 4, 255);
  }
  Rgba8Image& image() { return image_; }
  void set(int x, int y, Colour c) {
    if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) return;
    auto* p =
        &image_.pixels[(static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)) * 4];
    p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
  }
  void rect(int x0, int y0, int x1, int y1, Colour c) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) set(x, y, c);
  }
  // Bresenham, `thick` pixels wide; `dash` > 0 leaves gaps of that length.
  void line(int x0, int y0, int x1, int y1, Colour c, int thick = 1, int dash = 0) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy, step = 0;
    for (;;) {
      if (dash == 0 || (step / dash) % 2 == 0)
        rect(x0 - thick / 2, y0 - thick / 2, x0 + (thick - 1) / 2, y0 + (thick - 1) / 2, c);
      ++step;
      if (x0 == x1 && y0 == y1) break;
      const int e2 = 2 * err;
      if (e2 >= dy) err += dy, x0 += sx;
      if (e2 <= dx) err += dx, y0 += sy;
    }
  }
  // Square (llvmpipe), circle (softpipe) or triangle (llvmpipe-fp32), filled or an outline.
  void marker(int cx, int cy, SweepBackend backend, Colour c, bool filled, int r = 5) {
    for (int y = -r - 1; y <= r + 1; ++y)
      for (int x = -r - 1; x <= r + 1; ++x) {
        const auto inside = [&](int px, int py) {
          if (backend == SweepBackend::Llvmpipe)
            return std::abs(px) <= r - 1 && std::abs(py) <= r - 1;
          if (backend == SweepBackend::Softpipe) return px * px + py * py <= r * r;
          // Apex up: the half width grows from 0 at the top to r at the bottom.
          return py >= -r && py <= r && 2 * std::abs(px) <= (py + r);
        };
        if (!inside(x, y)) continue;
        const bool edge =
            !inside(x - 1, y) || !inside(x + 1, y) || !inside(x, y - 1) || !inside(x, y + 1);
        if (filled || edge) set(cx + x, cy + y, c);
        if (!filled && edge) set(cx + x + (x > 0 ? -1 : 1), cy + y, c);  // a 2-pixel outline
      }
  }
  void ring(int cx, int cy, int r, Colour c) {
    for (int y = -r - 1; y <= r + 1; ++y)
      for (int x = -r - 1; x <= r + 1; ++x) {
        const int d2 = x * x + y * y;
        if (d2 <= r * r && d2 >= (r - 2) * (r - 2)) set(cx + x, cy + y, c);
      }
  }

 private:
  Rgba8Image image_;
};

// A log axis over whole decades that hold [lo, hi].
struct LogAxis {
  double lo_decade = 0, hi_decade = 1;
  int from = 0, to = 1;  // pixels
  static LogAxis over(double lo, double hi, int from, int to) {
    LogAxis a;
    a.lo_decade = std::floor(std::log10(lo));
    a.hi_decade = std::max(std::ceil(std::log10(hi)), a.lo_decade + 1);
    a.from = from, a.to = to;
    return a;
  }
  int at(double v) const {
    const double t = (std::log10(v) - lo_decade) / (hi_decade - lo_decade);
    return from + static_cast<int>(std::lround(t * (to - from)));
  }
};

std::string decade_label(double decade) {
  const int e = static_cast<int>(decade);
  if (e >= 0 && e <= 3) return fmt::format("{}", static_cast<long>(std::lround(std::pow(10.0, e))));
  if (e == -1) return "0.1";
  if (e == -2) return "0.01";
  return fmt::format("1e{}", e);
}

void legend(Canvas& canvas, int x, int y) {
  Configuration pv, pf_m;
  pv.evaluation = scene::Evaluation::PerVertex;
  pf_m.evaluation = scene::Evaluation::PerFragment;
  Configuration pf_h = pf_m;
  pf_h.precision = "highp";
  int row = y;
  for (const auto& [config, text] :
       {std::pair{pv, "per-vertex"}, std::pair{pf_m, "per-fragment mediump"},
        std::pair{pf_h, "per-fragment highp"}}) {
    canvas.rect(x, row + 2, x + 14, row + 12, series_colour(config));
    draw_text(canvas.image(), x + 22, row, text, kBlack);
    row += 24;
  }
  row += 8;
  for (SweepBackend b : kAllBackends) {
    canvas.marker(x + 7, row + 7, b, kGrey, true);
    draw_text(canvas.image(), x + 22, row, to_string(b), kBlack);
    row += 24;
  }
  canvas.marker(x + 7, row + 7, SweepBackend::Softpipe, kGrey, false);
  draw_text(canvas.image(), x + 22, row, "ported (hollow)", kBlack);
  row += 32;
  canvas.line(x, row + 7, x + 14, row + 7, kBlack, 2);
  canvas.ring(x + 7, row + 7, 8, kBlack);
  draw_text(canvas.image(), x + 22, row, "pareto front", kBlack);
  row += 24;
  canvas.line(x, row + 7, x + 14, row + 7, kStep, 2, 4);
  draw_text(canvas.image(), x + 22, row, "one 8-bit step", kBlack);
}

}  // namespace

Rgba8Image tradeoff_plot(const std::vector<Point>& points, const std::vector<std::size_t>& members,
                         ErrorMetric metric, CostMetric cost) {
  Canvas canvas;
  std::vector<std::size_t> shown;
  double t_lo = INFINITY, t_hi = 0, e_lo = INFINITY, e_hi = 0;
  for (std::size_t i : members) {
    const Point& p = points[i];
    const double e = error_of(p, metric);
    const double t = cost_of(p, cost);
    if (!p.measured || !(e > 0.0) || !std::isfinite(e) || !(t > 0.0)) continue;
    shown.push_back(i);
    t_lo = std::min(t_lo, t), t_hi = std::max(t_hi, t);
    e_lo = std::min(e_lo, e), e_hi = std::max(e_hi, e);
  }
  const int x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;
  if (shown.empty()) {
    draw_text(canvas.image(), x0, kHeight / 2, "no measured points", kBlack);
    return std::move(canvas.image());
  }
  e_lo = std::min(e_lo, kOneStep), e_hi = std::max(e_hi, kOneStep);  // the step line always shows
  const LogAxis x = LogAxis::over(t_lo, t_hi, x0, x1);
  const LogAxis y =
      LogAxis::over(e_lo, e_hi, y0, y1);  // pixels grow downwards: larger error higher

  // Grid at decades and at 2 and 5 between them, labels at decades.
  for (double d = x.lo_decade; d <= x.hi_decade; ++d) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, d);
      if (std::log10(v) > x.hi_decade + 1e-9) break;
      canvas.line(x.at(v), y0, x.at(v), y1, kGrid);
    }
    const std::string label = decade_label(d);
    draw_text(canvas.image(), x.at(std::pow(10.0, d)) - plot::text_width(label) / 2, y0 + 10, label,
              kBlack);
  }
  for (double d = y.lo_decade; d <= y.hi_decade; ++d) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, d);
      if (std::log10(v) > y.hi_decade + 1e-9) break;
      canvas.line(x0, y.at(v), x1, y.at(v), kGrid);
    }
    const std::string label = decade_label(d);
    draw_text(canvas.image(), x0 - 10 - plot::text_width(label), y.at(std::pow(10.0, d)) - 7, label,
              kBlack);
  }
  canvas.line(x0, y0, x1, y0, kBlack, 2);
  canvas.line(x0, y0, x0, y1, kBlack, 2);
  canvas.line(x0, y.at(kOneStep), x1, y.at(kOneStep), kStep, 2, 6);
  const Configuration& picture = points[shown.front()].config;
  draw_text(
      canvas.image(), x0, 12,
      fmt::format("{} at {} px: {} abs error", picture.study, picture.canvas, to_string(metric)),
      kBlack);
  const std::string x_title = cost == CostMetric::Cpu ? "cpu ms per frame" : "ms per frame";
  draw_text(canvas.image(), (x0 + x1) / 2 - plot::text_width(x_title) / 2, y0 + 36, x_title,
            kBlack);

  for (std::size_t i : shown) {
    const Point& p = points[i];
    canvas.marker(x.at(cost_of(p, cost)), y.at(error_of(p, metric)), p.config.backend,
                  series_colour(p.config), p.config.form == ProgramForm::Source);
  }
  const auto front = pareto_front(points, shown, metric, cost);
  for (std::size_t k = 0; k < front.size(); ++k) {
    const Point& p = points[front[k]];
    const int px = x.at(cost_of(p, cost)), py = y.at(error_of(p, metric));
    canvas.ring(px, py, 9, kBlack);
    if (k + 1 < front.size()) {
      const Point& q = points[front[k + 1]];
      canvas.line(px, py, x.at(cost_of(q, cost)), y.at(error_of(q, metric)), kBlack, 2);
    }
  }
  legend(canvas, x1 + 24, kTop + 10);
  return std::move(canvas.image());
}

}  // namespace shadecheck::tradeoff
