#include "tradeoff/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include <cairo.h>
#include <fmt/format.h>

#include "tradeoff/measure.h"

namespace shadecheck::tradeoff {

namespace {

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
};

constexpr int kWidth = 960, kHeight = 620;
constexpr int kLeft = 96, kRight = 300, kTop = 40, kBottom = 70;  // margins; the legend sits right
constexpr Colour kBlack{0, 0, 0}, kGrid{225, 225, 225}, kGrey{120, 120, 120}, kStep{200, 40, 40};

// Series colours (evaluation and precision), from the usual colour-blind-safe palette.
Colour series_colour(const Configuration& c) {
  if (c.evaluation == scene::Evaluation::PerVertex) return {31, 119, 180};
  return c.precision == "highp" ? Colour{44, 160, 44} : Colour{255, 127, 14};
}

// A cairo image surface on a white ground. Lines lie on whole pixels (an even width on the
// pixel edge, an odd one through the centre) and markers are drawn without antialiasing, so each
// keeps its exact colour; text and the front's slanted lines are antialiased.
class Canvas {
 public:
  Canvas()
      : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, kHeight),
                 cairo_surface_destroy),
        cr_(cairo_create(surface_.get()), cairo_destroy) {
    cairo_set_source_rgb(cr(), 1, 1, 1);
    cairo_paint(cr());
    cairo_select_font_face(cr(), plot::kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                           CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr(), plot::kLabelSize);
  }
  cairo_t* cr() { return cr_.get(); }
  void colour(Colour c) { cairo_set_source_rgb(cr(), c.r / 255.0, c.g / 255.0, c.b / 255.0); }
  void rect(int x0, int y0, int x1, int y1, Colour c) {
    colour(c);
    cairo_rectangle(cr(), x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    cairo_fill(cr());
  }
  // From pixel (x0, y0) to (x1, y1), `thick` pixels wide (rows or columns from x - thick / 2);
  // `dash` > 0 leaves gaps of that length. A horizontal or vertical line fills whole pixels.
  void line(int x0, int y0, int x1, int y1, Colour c, int thick = 1, int dash = 0) {
    if (x0 == x1 || y0 == y1) {
      cairo_set_antialias(cr(), CAIRO_ANTIALIAS_NONE);
      const bool across = y0 == y1;
      const int from = across ? std::min(x0, x1) : std::min(y0, y1);
      const int to = across ? std::max(x0, x1) : std::max(y0, y1);
      const int step = dash > 0 ? 2 * dash : to - from + 1;
      for (int at = from; at <= to; at += step) {
        const int end = std::min(to, at + (dash > 0 ? dash : step) - 1);
        // As a square pen of `thick` pixels drawn along it: its ends too reach out by half.
        const int lo = at - thick / 2, hi = end + (thick - 1) / 2;
        if (across)
          rect(lo, y0 - thick / 2, hi, y0 + (thick - 1) / 2, c);
        else
          rect(x0 - thick / 2, lo, x0 + (thick - 1) / 2, hi, c);
      }
      cairo_set_antialias(cr(), CAIRO_ANTIALIAS_DEFAULT);
      return;
    }
    colour(c);
    cairo_set_line_width(cr(), thick);
    cairo_set_line_cap(cr(), CAIRO_LINE_CAP_ROUND);
    cairo_new_path(cr());
    cairo_move_to(cr(), x0 + 0.5, y0 + 0.5);
    cairo_line_to(cr(), x1 + 0.5, y1 + 0.5);
    cairo_stroke(cr());
  }
  // Square (llvmpipe), circle (softpipe) or triangle (llvmpipe-fp32), filled or a 2-pixel
  // outline, centred on pixel (cx, cy).
  void marker(int cx, int cy, SweepBackend backend, Colour c, bool filled, int r = 5) {
    colour(c);
    cairo_set_antialias(cr(), CAIRO_ANTIALIAS_NONE);
    const double x = cx + 0.5, y = cy + 0.5;
    cairo_new_path(cr());  // an arc would otherwise start with a line from the last text's end
    if (backend == SweepBackend::Llvmpipe) {
      cairo_rectangle(cr(), x - r + 0.5, y - r + 0.5, 2 * r - 1, 2 * r - 1);
    } else if (backend == SweepBackend::Softpipe) {
      cairo_arc(cr(), x, y, r, 0, 2 * M_PI);
    } else {  // apex up
      cairo_move_to(cr(), x, y - r);
      cairo_line_to(cr(), x + r, y + r);
      cairo_line_to(cr(), x - r, y + r);
      cairo_close_path(cr());
    }
    if (filled) {
      cairo_fill(cr());
    } else {
      cairo_set_line_width(cr(), 2);
      cairo_stroke(cr());
    }
    cairo_set_antialias(cr(), CAIRO_ANTIALIAS_DEFAULT);
  }
  void ring(int cx, int cy, int r, Colour c) {
    colour(c);
    cairo_set_line_width(cr(), 2);
    cairo_new_path(cr());
    cairo_arc(cr(), cx + 0.5, cy + 0.5, r - 1, 0, 2 * M_PI);
    cairo_stroke(cr());
  }
  // `text` with the top of its box at y (kLabelHeight tall).
  void text(int x, int y, std::string_view text, Colour c, double size = plot::kLabelSize) {
    colour(c);
    cairo_set_font_size(cr(), size);
    cairo_font_extents_t font;
    cairo_font_extents(cr(), &font);
    const std::string s(text);
    cairo_move_to(cr(), x, y + font.ascent);
    cairo_show_text(cr(), s.c_str());
    cairo_new_path(cr());
    cairo_set_font_size(cr(), plot::kLabelSize);
  }
  Rgba8Image image() {
    cairo_surface_flush(surface_.get());
    Rgba8Image out;
    out.width = kWidth;
    out.height = kHeight;
    out.pixels.resize(static_cast<std::size_t>(kWidth) * kHeight * 4);
    const unsigned char* data = cairo_image_surface_get_data(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    for (int y = 0; y < kHeight; ++y) {
      const auto* row =
          reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
      for (int x = 0; x < kWidth; ++x) {
        const std::uint32_t v = row[x];  // 0x00RRGGBB, native-endian
        auto* p =
            &out.pixels[(static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)) * 4];
        p[0] = static_cast<std::uint8_t>(v >> 16), p[1] = static_cast<std::uint8_t>(v >> 8),
        p[2] = static_cast<std::uint8_t>(v), p[3] = 255;
      }
    }
    return out;
  }

 private:
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_;
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr_;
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
    canvas.text(x + 22, row, text, kBlack);
    row += 24;
  }
  row += 8;
  for (SweepBackend b : kAllBackends) {
    canvas.marker(x + 7, row + 7, b, kGrey, true);
    canvas.text(x + 22, row, to_string(b), kBlack);
    row += 24;
  }
  canvas.marker(x + 7, row + 7, SweepBackend::Softpipe, kGrey, false);
  canvas.text(x + 22, row, "ported (hollow)", kBlack);
  row += 32;
  canvas.line(x, row + 7, x + 14, row + 7, kBlack, 2);
  canvas.ring(x + 7, row + 7, 8, kBlack);
  canvas.text(x + 22, row, "Pareto front", kBlack);
  row += 24;
  canvas.line(x, row + 7, x + 14, row + 7, kStep, 2, 4);
  canvas.text(x + 22, row, "one 8-bit step", kBlack);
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
    canvas.text(x0, kHeight / 2, "no measured points", kBlack);
    return canvas.image();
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
    canvas.text(x.at(std::pow(10.0, d)) - plot::text_width(label) / 2, y0 + 10, label, kBlack);
  }
  for (double d = y.lo_decade; d <= y.hi_decade; ++d) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, d);
      if (std::log10(v) > y.hi_decade + 1e-9) break;
      canvas.line(x0, y.at(v), x1, y.at(v), kGrid);
    }
    const std::string label = decade_label(d);
    canvas.text(x0 - 10 - plot::text_width(label), y.at(std::pow(10.0, d)) - plot::kLabelHeight / 2,
                label, kBlack);
  }
  canvas.line(x0, y0, x1, y0, kBlack, 2);
  canvas.line(x0, y0, x0, y1, kBlack, 2);
  canvas.line(x0, y.at(kOneStep), x1, y.at(kOneStep), kStep, 2, 6);
  const Configuration& picture = points[shown.front()].config;
  canvas.text(x0, 10,
              fmt::format("{} at {} px: {} absolute error against time", picture.study,
                          picture.canvas, to_string(metric)),
              kBlack, 17.0);
  const std::string x_title =
      cost == CostMetric::Cpu ? "CPU ms per frame" : "Wall-clock ms per frame";
  canvas.text((x0 + x1) / 2 - plot::text_width(x_title) / 2, y0 + 36, x_title, kBlack);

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
  return canvas.image();
}

namespace plot {

int text_width(std::string_view text) {
  // Measured on a surface of its own with the labels' font, as Canvas::text draws it.
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
  cairo_select_font_face(cr.get(), kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr.get(), kLabelSize);
  cairo_text_extents_t extents;
  const std::string s(text);
  cairo_text_extents(cr.get(), s.c_str(), &extents);
  return static_cast<int>(std::lround(extents.x_advance));
}

}  // namespace plot

}  // namespace shadecheck::tradeoff
