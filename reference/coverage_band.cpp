#include "reference/coverage_band.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

namespace shadecheck::reference {

namespace {

constexpr double kUnit = 0x1p-24;  // fp32's unit roundoff

// The float nearest to `v` on the side away from `towards`' opposite: below v when rounding
// down, above when rounding up, so that an interval of doubles becomes one of floats holding it.
float outward(double v, bool down) {
  float f = static_cast<float>(v);
  if (down && static_cast<double>(f) > v)
    f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  if (!down && static_cast<double>(f) < v)
    f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

double distance_to_integer(double v) { return std::fabs(v - std::nearbyint(v)); }

}  // namespace

glm::vec4 clip_position_error(const Mat4<float>& mvp, const Vec4<float>& position) {
  // A four-term dot product in any order, fused or not, is within gamma_4 of the sum of its
  // terms' magnitudes from exact (Higham, Accuracy and Stability, section 3.1); the reference's
  // own fp32 result is too, so the two are within twice that of each other.
  const double gamma4 = 4.0 * kUnit / (1.0 - 4.0 * kUnit);
  const float p[4] = {position.x, position.y, position.z, position.w};
  glm::dvec4 sum(0.0);
  for (std::size_t j = 0; j < 4; ++j) {
    const Vec4<float>& c = mvp.columns[j];
    const double pj = std::fabs(static_cast<double>(p[j]));
    sum += glm::dvec4(std::fabs(c.x), std::fabs(c.y), std::fabs(c.z), std::fabs(c.w)) * pj;
  }
  const glm::dvec4 e = sum * (2.0 * gamma4);
  return {outward(e.x, false), outward(e.y, false), outward(e.z, false), outward(e.w, false)};
}

glm::vec4 clipped_position_error(const std::array<double, 3>& weights,
                                 const std::array<glm::vec4, 3>& corner_errors) {
  // The new vertex is a weighted sum of the corners; the weights come from plane distances the
  // corners' errors move too, which slides the vertex along the clipped edge by at most as much
  // again for the x and y planes (the edge's other end stays where the corners put it).
  glm::dvec4 e(0.0);
  for (std::size_t k = 0; k < 3; ++k) e += std::fabs(weights[k]) * glm::dvec4(corner_errors[k]);
  e *= 2.0;
  return {outward(e.x, false), outward(e.y, false), outward(e.z, false), outward(e.w, false)};
}

glm::vec2 window_error(const glm::vec4& clip, const glm::vec4& clip_error, glm::vec2 scale,
                       glm::vec2 translate) {
  const double w = std::fabs(static_cast<double>(clip.w)), ew = clip_error.w;
  if (!(ew < w)) return glm::vec2(std::numeric_limits<float>::infinity());
  glm::vec2 out;
  for (int a = 0; a < 2; ++a) {
    const double ndc = std::fabs(static_cast<double>(clip[a]) / static_cast<double>(clip.w));
    // x / w moves by at most (ex + |x / w| ew) / (|w| - ew) when x and w move by ex and ew.
    const double moved = (static_cast<double>(clip_error[a]) + ndc * ew) / (w - ew) * scale[a];
    // Each side rounds 1 / w, x * (1 / w), the scale and the translation: four roundings of at
    // most these magnitudes, on both sides.
    const double rounding = 8.0 * kUnit * (ndc * scale[a] + std::fabs(translate[a]));
    out[a] = outward(moved + rounding, false);
  }
  return out;
}

float inverse_w_error(float w, float w_error) {
  const double magnitude = std::fabs(static_cast<double>(w)), e = w_error;
  if (!(e < magnitude)) return std::numeric_limits<float>::infinity();
  return outward(e / (magnitude - e) + 6.0 * kUnit, false);
}

std::int64_t snap(float window_coordinate, int subpixel_bits) {
  return static_cast<std::int64_t>(
      std::nearbyint((window_coordinate - 0.5f) * static_cast<float>(1 << subpixel_bits)));
}

namespace {

// Row y's run [first, end) of a triangle's coverage set-up; false when it has none there.
template <class Coverage, class EdgeRun, class ScanRun>
bool row_run(const Coverage& c, int y, int width, int& first, int& end, bool edge_function,
             EdgeRun edge_run, ScanRun scan_run) {
  if (edge_function) {
    if (y < c.y_begin || y >= c.y_end) return false;
    edge_run(c, y, first, end);
    return first < end;
  }
  for (const auto& part : c.parts)
    if (scan_run(part, y, first, end)) {
      first = std::max(first, 0);
      end = std::min(end, width);
      return first < end;
    }
  return false;
}

}  // namespace

bool CoverageBand::uncertain(const Rasterizer& raster, const RasterTriangle& tri) {
  const RasterizerOptions& o = raster.options_;
  // Where the backend's positions are the reference's, so is its coverage.
  if (std::all_of(tri.v.begin(), tri.v.end(),
                  [](const WindowVertex& v) { return v.error_x == 0 && v.error_y == 0; }))
    return false;
  if (o.coverage == CoverageRule::EdgeFunction) {
    // A snapped coordinate is certain unless its error reaches a rounding boundary of the grid.
    const double one = static_cast<double>(1 << o.subpixel_bits);
    for (const WindowVertex& v : tri.v)
      for (const auto& [p, e] : {std::pair{v.x, v.error_x}, std::pair{v.y, v.error_y}}) {
        if (!(e < 0.25)) return true;
        if (distance_to_integer((static_cast<double>(p) - 0.5) * one - 0.5) <=
            static_cast<double>(e) * one + 1e-3)
          return true;
      }
    return false;
  }
  // The float walk: a row's span ends (int)(x_edge + 0.5) and its rows ceil(y - 0.5) change only
  // where those values lie within the vertices' errors (times the edges' slopes) of an integer.
  double largest = 1.0, error = 0.0;
  for (const WindowVertex& v : tri.v) {
    largest = std::max(
        {largest, std::fabs(static_cast<double>(v.x)), std::fabs(static_cast<double>(v.y))});
    error = std::max({error, static_cast<double>(v.error_x), static_cast<double>(v.error_y)});
  }
  const double reach = 2.0 * (error + 8.0 * kUnit * largest);
  for (const WindowVertex& v : tri.v)
    if (distance_to_integer(static_cast<double>(v.y) - 0.5) <= reach) return true;
  const auto c = raster.scanline_setup(tri);
  for (const auto& p : c.parts)
    for (int row = 0; row < p.lines; ++row) {
      const double l = p.left_sx + static_cast<float>(row) * p.left_dxdy;
      const double r = p.right_sx + static_cast<float>(row) * p.right_dxdy;
      if (distance_to_integer(l) <= reach * (1.0 + std::fabs(p.left_dxdy)) ||
          distance_to_integer(r) <= reach * (1.0 + std::fabs(p.right_dxdy)))
        return true;
    }
  return false;
}

CoverageBand::Uncertain CoverageBand::spans(const Rasterizer& raster, const RasterTriangle& tri) {
  const RasterizerOptions& o = raster.options_;
  const bool edge_function = o.coverage == CoverageRule::EdgeFunction;
  std::vector<Rasterizer::TriangleCoverage> placements;
  if (edge_function) {
    // Each snapped coordinate's lowest and highest value: with errors below one grid step (the
    // fp32 case) those are all its values, and the placements are every combination.
    std::array<std::int64_t, 6> low{}, high{};
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t a = 0; a < 2; ++a) {
        const float p = a == 0 ? tri.v[k].x : tri.v[k].y;
        const double e = a == 0 ? tri.v[k].error_x : tri.v[k].error_y;
        const std::int64_t n = snap(p, o.subpixel_bits);
        low[2 * k + a] =
            std::min(n, snap(outward(static_cast<double>(p) - e, true), o.subpixel_bits));
        high[2 * k + a] =
            std::max(n, snap(outward(static_cast<double>(p) + e, false), o.subpixel_bits));
      }
    for (unsigned combo = 0; combo < 64; ++combo) {
      std::array<std::int64_t, 3> x{}, y{};
      bool repeated = false;
      for (std::size_t i = 0; i < 6; ++i) {
        const bool up = (combo >> i) & 1U;
        if (up && low[i] == high[i]) repeated = true;
        (i % 2 == 0 ? x : y)[i / 2] = up ? high[i] : low[i];
      }
      if (!repeated) placements.push_back(raster.edge_function_setup(x, y));
    }
  } else {
    double largest = 1.0;
    for (const WindowVertex& v : tri.v)
      largest = std::max(
          {largest, std::fabs(static_cast<double>(v.x)), std::fabs(static_cast<double>(v.y))});
    // Moving both ends of an edge by the walk's own rounding covers the rounding of its steps.
    const double slack = 8.0 * kUnit * largest;
    placements.push_back(raster.scanline_setup(tri));
    for (unsigned combo = 0; combo < 64; ++combo) {
      RasterTriangle moved = tri;
      for (std::size_t i = 0; i < 6; ++i) {
        WindowVertex& v = moved.v[i / 2];
        const double e = (i % 2 == 0 ? v.error_x : v.error_y) + slack;
        float& p = i % 2 == 0 ? v.x : v.y;
        p = outward(static_cast<double>(p) + ((combo >> i) & 1U ? e : -e), !((combo >> i) & 1U));
      }
      placements.push_back(raster.scanline_setup(moved));
    }
  }

  Uncertain out;
  int y_begin = INT_MAX, y_end = INT_MIN;
  for (const auto& c : placements) {
    if (c.y_begin >= c.y_end) continue;
    y_begin = std::min(y_begin, c.y_begin);
    y_end = std::max(y_end, c.y_end);
  }
  if (y_begin >= y_end) return out;
  out.y_begin = y_begin;
  out.rows.assign(static_cast<std::size_t>(y_end - y_begin),
                  RowSpans{INT_MAX, INT_MIN, INT_MIN, INT_MAX});
  const auto edge_run = [&](const Rasterizer::TriangleCoverage& c, int y, int& f, int& e) {
    raster.edge_function_run(c, y, f, e);
  };
  const auto scan_run = [&](const Rasterizer::TriangleCoverage::Part& p, int y, int& f, int& e) {
    return raster.scanline_run(p, y, f, e);
  };
  for (int y = y_begin; y < y_end; ++y) {
    RowSpans& r = out.rows[static_cast<std::size_t>(y - y_begin)];
    for (const auto& c : placements) {
      int first = 0, end = 0;
      if (row_run(c, y, o.width, first, end, edge_function, edge_run, scan_run)) {
        r.possible_first = std::min(r.possible_first, first);
        r.possible_end = std::max(r.possible_end, end);
        r.certain_first = std::max(r.certain_first, first);
        r.certain_end = std::min(r.certain_end, end);
      } else {
        r.certain_first = INT_MAX;
        r.certain_end = INT_MIN;
      }
    }
  }
  return out;
}

int CoverageBand::covers(const Rasterizer& raster, std::size_t triangle, const Uncertain* spans,
                         int x, int y) {
  if (spans != nullptr) {
    if (y < spans->y_begin || y >= spans->y_begin + static_cast<int>(spans->rows.size())) return 0;
    const RowSpans& r = spans->rows[static_cast<std::size_t>(y - spans->y_begin)];
    if (x >= r.certain_first && x < r.certain_end) return 2;
    return x >= r.possible_first && x < r.possible_end ? 1 : 0;
  }
  const RasterizerOptions& o = raster.options_;
  int first = 0, end = 0;
  const bool run = row_run(
      raster.coverage_[triangle], y, o.width, first, end, o.coverage == CoverageRule::EdgeFunction,
      [&](const Rasterizer::TriangleCoverage& c, int yy, int& f, int& e) {
        raster.edge_function_run(c, yy, f, e);
      },
      [&](const Rasterizer::TriangleCoverage::Part& p, int yy, int& f, int& e) {
        return raster.scanline_run(p, yy, f, e);
      });
  return run && x >= first && x < end ? 2 : 0;
}

std::vector<UndecidedPixel> CoverageBand::find(const Rasterizer& raster) {
  const auto& triangles = raster.triangles_;
  const int width = raster.options_.width, height = raster.options_.height;
  std::vector<std::int32_t> slot(triangles.size(), -1);
  std::vector<Uncertain> uncertain_spans;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    if (!uncertain(raster, triangles[i])) continue;
    slot[i] = static_cast<std::int32_t>(uncertain_spans.size());
    uncertain_spans.push_back(spans(raster, triangles[i]));
  }

  // The pixels some triangle covers in some placement of its vertices and not in all.
  std::vector<std::size_t> pixels;
  for (const Uncertain& u : uncertain_spans)
    for (std::size_t r = 0; r < u.rows.size(); ++r) {
      const int y = u.y_begin + static_cast<int>(r);
      if (y < 0 || y >= height) continue;
      const RowSpans& s = u.rows[r];
      const auto add = [&](int from, int to) {
        for (int x = std::max(from, 0); x < std::min(to, width); ++x)
          pixels.push_back(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                           static_cast<std::size_t>(x));
      };
      if (s.certain_first < s.certain_end) {
        add(s.possible_first, s.certain_first);
        add(s.certain_end, s.possible_end);
      } else {
        add(s.possible_first, s.possible_end);
      }
    }
  std::sort(pixels.begin(), pixels.end());
  pixels.erase(std::unique(pixels.begin(), pixels.end()), pixels.end());

  std::vector<UndecidedPixel> out;
  struct Fragment {
    std::int32_t triangle;
    double depth;
    bool certain;
  };
  std::vector<Fragment> fragments;
  for (const std::size_t pixel : pixels) {
    const int x = static_cast<int>(pixel % static_cast<std::size_t>(width));
    const int y = static_cast<int>(pixel / static_cast<std::size_t>(width));
    fragments.clear();
    for (std::size_t j = 0; j < triangles.size(); ++j) {
      const Uncertain* s =
          slot[j] >= 0 ? &uncertain_spans[static_cast<std::size_t>(slot[j])] : nullptr;
      if (const int c = covers(raster, j, s, x, y); c > 0) {
        const auto t = static_cast<std::int32_t>(j);
        fragments.push_back({t, raster.depth_at(t, x, y), c == 2});
      }
    }
    // A fragment may win unless one that is surely there is nearer by more than the two depth
    // planes' errors; the clear shows only where no fragment is surely there.
    const auto beaten = [&](const Fragment& f) {
      return std::any_of(fragments.begin(), fragments.end(), [&](const Fragment& g) {
        return g.certain &&
               g.depth < f.depth - (triangles[static_cast<std::size_t>(f.triangle)].depth_error +
                                    triangles[static_cast<std::size_t>(g.triangle)].depth_error);
      });
    };
    UndecidedPixel u{pixel, {raster.hit(pixel).triangle}};
    std::stable_sort(fragments.begin(), fragments.end(),
                     [](const Fragment& a, const Fragment& b) { return a.depth < b.depth; });
    for (const Fragment& f : fragments)
      if (f.triangle != u.candidates[0] && !beaten(f)) u.candidates.push_back(f.triangle);
    const bool surely_drawn = std::any_of(fragments.begin(), fragments.end(),
                                          [](const Fragment& f) { return f.certain; });
    if (!surely_drawn && u.candidates[0] >= 0) u.candidates.push_back(-1);
    if (u.candidates.size() >= 2) out.push_back(std::move(u));
  }
  return out;
}

}  // namespace shadecheck::reference
