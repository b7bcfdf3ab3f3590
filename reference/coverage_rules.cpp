// The two coverage rules the rasterizer follows, each as its backend computes it: llvmpipe's
// fixed-point half-edge functions and softpipe's float scanline walk. Kept apart from
// rasterizer.cpp, which orders the fragments, tests depth and keeps the hits.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "reference/coverage_band.h"
#include "reference/rasterizer.h"

namespace shadecheck::reference {

// llvmpipe's lp_setup_tri.c: snap, orient counter-clockwise (positive fixed-point area), three
// half-edge functions c_i - dcdx_i X + dcdy_i Y, a pixel is inside when all are > 0; the +1 bias
// on left edges (dcdx < 0) and on horizontal edges with dcdy > 0 makes exact hits count there.
Rasterizer::TriangleCoverage Rasterizer::edge_function_setup(const RasterTriangle& tri) const {
  std::array<std::int64_t, 3> x{}, y{};
  for (std::size_t k = 0; k < 3; ++k) {
    x[k] = snap(tri.v[k].x, options_.subpixel_bits);
    y[k] = snap(tri.v[k].y, options_.subpixel_bits);
  }
  return edge_function_setup(x, y);
}

Rasterizer::TriangleCoverage Rasterizer::edge_function_setup(std::array<std::int64_t, 3> x,
                                                             std::array<std::int64_t, 3> y) const {
  TriangleCoverage out;
  const int bits = options_.subpixel_bits;
  const std::int64_t area = (x[0] - x[1]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[0] - y[1]);
  // Facing from the snapped area, as lp_setup_tri.c's triangle_ccw and triangle_cw decide it;
  // this area is negative for a triangle counter-clockwise in GL's y-up window coordinates.
  if (area == 0 || culled(area < 0)) return out;
  if (area < 0) {
    std::swap(x[0], x[1]);
    std::swap(y[0], y[1]);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t j = (i + 1) % 3;
    out.dcdx[i] = y[i] - y[j];
    out.dcdy[i] = x[i] - x[j];
    out.c[i] = out.dcdx[i] * x[i] - out.dcdy[i] * y[i];
    if (out.dcdx[i] < 0 || (out.dcdx[i] == 0 && out.dcdy[i] > 0)) out.c[i] += 1;
  }
  const std::int64_t min_x = std::min({x[0], x[1], x[2]}), max_x = std::max({x[0], x[1], x[2]});
  const std::int64_t min_y = std::min({y[0], y[1], y[2]}), max_y = std::max({y[0], y[1], y[2]});
  out.x_first = static_cast<int>(std::max<std::int64_t>(-((-min_x) >> bits), 0));
  out.x_last = static_cast<int>(std::min<std::int64_t>(max_x >> bits, options_.width - 1));
  out.y_begin = static_cast<int>(std::max<std::int64_t>(-((-min_y) >> bits), 0));
  out.y_end = static_cast<int>(std::min<std::int64_t>(max_y >> bits, options_.height - 1)) + 1;
  return out;
}

void Rasterizer::edge_function_run(const TriangleCoverage& t, int py, int& first_x,
                                   int& end_x) const {
  const int bits = options_.subpixel_bits;
  const int px0 = t.x_first;
  // Along the row, edge i is e_i - step_i n at px0 + n: a linear function of n, so the pixels
  // where all three are positive are one run, found by division instead of a test per pixel.
  std::int64_t first = px0, last = t.x_last;
  for (int i = 0; i < 3 && first <= last; ++i) {
    const std::int64_t e =
        t.c[i] - t.dcdx[i] * (std::int64_t{px0} << bits) + t.dcdy[i] * (std::int64_t{py} << bits);
    const std::int64_t step = t.dcdx[i] << bits;
    if (step > 0) {  // falling: positive while n <= (e - 1) / step
      if (e <= 0)
        first = last + 1;
      else
        last = std::min(last, px0 + (e - 1) / step);
    } else if (step < 0) {  // rising: positive from n = -e / -step + 1 on
      if (e <= 0) first = std::max(first, px0 + (-e) / (-step) + 1);
    } else if (e <= 0) {
      first = last + 1;
    }
  }
  first_x = static_cast<int>(first);
  end_x = first <= last ? static_cast<int>(last) + 1 : static_cast<int>(first);
}

// softpipe's sp_setup.c, in its float arithmetic: sort by y, walk the major edge and the two
// minor edges, one span [left, right) per row. Rows: ceil(y_min - 0.5) up to, excluding,
// ceil(y_max - 0.5); a row's span ends are (int)(x_edge + 0.5) (truncation). Each row's ends
// come from its edges' start and slope alone, so rows can be taken in any order.
Rasterizer::TriangleCoverage Rasterizer::scanline_setup(const RasterTriangle& tri) const {
  struct Edge {
    float dx = 0, dy = 0, dxdy = 0, sx = 0, sy = 0;
    int lines = 0;
  };
  TriangleCoverage out;
  const WindowVertex *v0 = &tri.v[0], *v1 = &tri.v[1], *v2 = &tri.v[2];
  const WindowVertex *vmin, *vmid, *vmax;
  if (v0->y <= v1->y) {
    if (v1->y <= v2->y) {
      vmin = v0;
      vmid = v1;
      vmax = v2;
    } else if (v2->y <= v0->y) {
      vmin = v2;
      vmid = v0;
      vmax = v1;
    } else {
      vmin = v0;
      vmid = v2;
      vmax = v1;
    }
  } else {
    if (v0->y <= v2->y) {
      vmin = v1;
      vmid = v0;
      vmax = v2;
    } else if (v2->y <= v1->y) {
      vmin = v2;
      vmid = v1;
      vmax = v0;
    } else {
      vmin = v1;
      vmid = v2;
      vmax = v0;
    }
  }
  Edge ebot, emaj, etop;
  ebot.dx = vmid->x - vmin->x;
  ebot.dy = vmid->y - vmin->y;
  emaj.dx = vmax->x - vmin->x;
  emaj.dy = vmax->y - vmin->y;
  etop.dx = vmax->x - vmid->x;
  etop.dy = vmax->y - vmid->y;
  const float area = emaj.dx * ebot.dy - ebot.dx * emaj.dy;
  const float oneoverarea = 1.0f / area;
  if (!std::isfinite(oneoverarea)) return out;
  if (options_.cull_face != scene::CullFace::None) {
    // Facing from the float determinant of the unsorted vertices, as draw's cull stage and
    // sp_setup.c compute it: e = v0 - v2, f = v1 - v2, positive when counter-clockwise.
    const float ex = v0->x - v2->x, ey = v0->y - v2->y, fx = v1->x - v2->x, fy = v1->y - v2->y;
    const float det = ex * fy - ey * fx;
    if (det == 0.0f || culled(det > 0.0f)) return out;
  }

  const float vmin_x = vmin->x + 0.5f, vmid_x = vmid->x + 0.5f;
  const float vmin_y = vmin->y - 0.5f, vmid_y = vmid->y - 0.5f, vmax_y = vmax->y - 0.5f;
  auto setup = [](Edge& e, float start_x, float start_y, float end_y) {
    e.sy = std::ceil(start_y);
    e.lines = static_cast<int>(std::ceil(end_y - e.sy));
    e.dxdy = e.dy != 0.0f ? e.dx / e.dy : 0.0f;
    e.sx = start_x + (e.sy - start_y) * e.dxdy;
  };
  setup(emaj, vmin_x, vmin_y, vmax_y);
  setup(etop, vmid_x, vmid_y, vmax_y);
  setup(ebot, vmin_x, vmin_y, vmid_y);

  // The lower part, then the upper; each moves its edges on by its lines, in float as softpipe
  // does.
  auto part = [&](Edge& left_edge, Edge& right_edge, int lines, TriangleCoverage::Part& p) {
    p.sy = static_cast<int>(left_edge.sy);
    p.lines = lines;
    p.left_sx = left_edge.sx;
    p.left_dxdy = left_edge.dxdy;
    p.right_sx = right_edge.sx;
    p.right_dxdy = right_edge.dxdy;
    left_edge.sx += static_cast<float>(lines) * left_edge.dxdy;
    right_edge.sx += static_cast<float>(lines) * right_edge.dxdy;
    left_edge.sy += static_cast<float>(lines);
    right_edge.sy += static_cast<float>(lines);
  };
  if (oneoverarea < 0.0f) {  // major edge on the left
    part(emaj, ebot, ebot.lines, out.parts[0]);
    part(emaj, etop, etop.lines, out.parts[1]);
  } else {
    part(ebot, emaj, ebot.lines, out.parts[0]);
    part(etop, emaj, etop.lines, out.parts[1]);
  }
  out.y_begin = options_.height;
  out.y_end = 0;
  for (const auto& p : out.parts) {
    if (p.lines <= 0) continue;
    out.y_begin = std::min(out.y_begin, std::max(p.sy, 0));
    out.y_end = std::max(out.y_end, std::min(p.sy + p.lines, options_.height));
  }
  return out;
}

bool Rasterizer::scanline_run(const TriangleCoverage::Part& p, int y, int& first_x,
                              int& end_x) const {
  const int row = y - p.sy;
  if (row < 0 || row >= p.lines) return false;
  const int left = static_cast<int>(p.left_sx + static_cast<float>(row) * p.left_dxdy);
  const int right = static_cast<int>(p.right_sx + static_cast<float>(row) * p.right_dxdy);
  first_x = std::max(left, 0);
  end_x = std::min(right, options_.width);
  return true;
}

}  // namespace shadecheck::reference
