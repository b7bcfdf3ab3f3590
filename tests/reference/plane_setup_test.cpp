// The bound on Mesa's evaluation of an attribute's planes (reference/plane_setup.h) holds for
// both ways Mesa sets the planes up and evaluates them, on ordinary and on sliver triangles, at
// fragments inside them and within the box around them; and on slivers it stays small where a
// bound on each term's magnitude would not.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>

#include "reference/coverage_band.h"
#include "reference/plane_setup.h"

namespace shadecheck::reference {
namespace {

constexpr double kU = 0x1p-24;

struct Corner {
  float x, y, inv_w, value;
};

// A plane set up and evaluated as softpipe does (sp_setup.c): differences from the lowest vertex,
// which is also the anchor, a pixel offset of one half, and one evaluation at the pixel.
float softpipe_plane(std::array<Corner, 3> c, bool per_w, int px, int py) {
  std::sort(c.begin(), c.end(), [](const Corner& a, const Corner& b) { return a.y < b.y; });
  float a[3];
  for (int k = 0; k < 3; ++k) a[k] = per_w ? c[k].value * c[k].inv_w : c[k].inv_w;
  const float bot_dx = c[1].x - c[0].x, bot_dy = c[1].y - c[0].y;
  const float maj_dx = c[2].x - c[0].x, maj_dy = c[2].y - c[0].y;
  const float area = maj_dx * bot_dy - bot_dx * maj_dy;
  const float inverse = 1.0f / area;
  const float bot_da = a[1] - a[0], maj_da = a[2] - a[0];
  const float dadx = (bot_dy * maj_da - bot_da * maj_dy) * inverse;
  const float dady = (maj_dx * bot_da - maj_da * bot_dx) * inverse;
  const float a0 = a[0] - (dadx * (c[0].x - 0.5f) + dady * (c[0].y - 0.5f));
  return a0 + dadx * static_cast<float>(px) + dady * static_cast<float>(py);
}

// As llvmpipe does (lp_state_setup.c, lp_bld_interp.c): differences from the first vertex in
// draw order, the anchor at the pixel centre's origin, evaluated at the 4x4 block's corner and
// then the pixel's offset within the block.
float llvmpipe_plane(const std::array<Corner, 3>& c, bool per_w, int px, int py) {
  float a[3];
  for (int k = 0; k < 3; ++k) a[k] = per_w ? c[k].value * c[k].inv_w : c[k].inv_w;
  const float dx01 = c[0].x - c[1].x, dy01 = c[0].y - c[1].y;
  const float dx20 = c[2].x - c[0].x, dy20 = c[2].y - c[0].y;
  const float inverse = 1.0f / (dx01 * dy20 - dx20 * dy01);
  const float da01 = a[0] - a[1], da20 = a[2] - a[0];
  const float dadx = (da01 * dy20 - dy01 * da20) * inverse;
  const float dady = (dx01 * da20 - da01 * dx20) * inverse;
  const float a0 = a[0] - (dadx * (c[0].x - 0.5f) + dady * (c[0].y - 0.5f));
  const int bx = px & ~3, by = py & ~3;
  const float corner = a0 + dadx * static_cast<float>(bx) + dady * static_cast<float>(by);
  return corner + (dadx * static_cast<float>(px - bx) + dady * static_cast<float>(py - by));
}

// The screen-linear barycentrics of (x, y) over the corners, in double.
std::array<double, 3> barycentrics(const std::array<Corner, 3>& c, double x, double y) {
  const double area =
      (static_cast<double>(c[1].x) - c[0].x) * (static_cast<double>(c[2].y) - c[0].y) -
      (static_cast<double>(c[2].x) - c[0].x) * (static_cast<double>(c[1].y) - c[0].y);
  std::array<double, 3> l{};
  for (int k = 0; k < 3; ++k) {
    const Corner& p = c[(k + 1) % 3];
    const Corner& q = c[(k + 2) % 3];
    l[static_cast<std::size_t>(k)] =
        ((static_cast<double>(p.x) - x) * (static_cast<double>(q.y) - y) -
         (static_cast<double>(q.x) - x) * (static_cast<double>(p.y) - y)) /
        area;
  }
  return l;
}

RasterTriangle triangle_of(const std::array<Corner, 3>& c) {
  RasterTriangle t;
  for (std::size_t k = 0; k < 3; ++k) {
    t.v[k].x = c[k].x;
    t.v[k].y = c[k].y;
    t.v[k].inv_w = c[k].inv_w;
    t.v[k].error_inv_w = inverse_w_error(1.0f / c[k].inv_w, 0.0f);
  }
  return t;
}

// Random triangles in a 400x400 framebuffer: ordinary ones, and slivers whose third vertex lies
// within a tenth of a pixel of the line through the other two, with 1/w and the values close
// together across the triangle as on a smooth mesh.
std::array<Corner, 3> random_triangle(std::mt19937& rng, bool sliver) {
  std::uniform_real_distribution<float> position(0.0f, 400.0f), unit(0.0f, 1.0f);
  std::array<Corner, 3> c{};
  const float w = 0.05f + unit(rng), value = 2.0f * unit(rng) - 1.0f;
  for (auto& k : c) {
    k.x = position(rng);
    k.y = position(rng);
    k.inv_w = w * (1.0f + 0.05f * (unit(rng) - 0.5f));
    k.value = value + 0.1f * (unit(rng) - 0.5f);
  }
  if (sliver) {
    const float t = unit(rng), off = 0.1f * unit(rng) + 1e-3f;
    const float dx = c[1].x - c[0].x, dy = c[1].y - c[0].y;
    const float length = std::sqrt(dx * dx + dy * dy);
    c[2].x = c[0].x + t * dx - off * dy / length;
    c[2].y = c[0].y + t * dy + off * dx / length;
  }
  return c;
}

struct Worst {
  double ratio = 0.0;     // largest |error| / bound
  double relative = 0.0;  // largest bound / |value|
  std::size_t fragments = 0;
};

Worst check_triangles(bool sliver) {
  std::mt19937 rng(sliver ? 7 : 3);
  Worst worst;
  for (int n = 0; n < 400; ++n) {
    const std::array<Corner, 3> c = random_triangle(rng, sliver);
    const RasterTriangle tri = triangle_of(c);
    const PlaneError value_plane =
        plane_evaluation_error(tri, {c[0].value, c[1].value, c[2].value}, true);
    const PlaneError w_plane =
        plane_evaluation_error(tri, {c[0].inv_w, c[1].inv_w, c[2].inv_w}, false);
    float x_low = 1e9f, x_high = -1e9f, y_low = 1e9f, y_high = -1e9f;
    for (const Corner& k : c) {
      x_low = std::min(x_low, k.x);
      x_high = std::max(x_high, k.x);
      y_low = std::min(y_low, k.y);
      y_high = std::max(y_high, k.y);
    }
    // Every pixel of the box widened by two pixels, at most 600 of them spread over it.
    const int x0 = static_cast<int>(std::floor(x_low)) - 2, x1 = static_cast<int>(x_high) + 2;
    const int y0 = static_cast<int>(std::floor(y_low)) - 2, y1 = static_cast<int>(y_high) + 2;
    const int step =
        std::max(1, static_cast<int>(std::sqrt((x1 - x0 + 1.0) * (y1 - y0 + 1.0) / 600.0)));
    for (int py = std::max(y0, 0); py <= y1; py += step)
      for (int px = std::max(x0, 0); px <= x1; px += step) {
        const double cx = px + 0.5, cy = py + 0.5;
        if (cx < x_low - 2 || cx > x_high + 2 || cy < y_low - 2 || cy > y_high + 2) continue;
        const std::array<double, 3> l = barycentrics(c, cx, cy);
        double q = 0.0, a = 0.0, weight_sum = 0.0;
        for (std::size_t k = 0; k < 3; ++k) {
          q += l[k] * c[k].inv_w;
          a += l[k] * static_cast<double>(c[k].inv_w) * c[k].value;
          weight_sum += std::fabs(l[k]);
        }
        if (!(q > 0.0)) continue;
        const double exact = a / q;
        const double bound = perspective_interpolation_error(std::fabs(exact), q, weight_sum,
                                                             value_plane, w_plane, kU);
        for (const bool llvmpipe : {false, true}) {
          const float planes[2] = {
              llvmpipe ? llvmpipe_plane(c, true, px, py) : softpipe_plane(c, true, px, py),
              llvmpipe ? llvmpipe_plane(c, false, px, py) : softpipe_plane(c, false, px, py)};
          const double computed = static_cast<double>(planes[0] / planes[1]);
          const double error = std::fabs(computed - exact);
          EXPECT_LE(error, bound) << (llvmpipe ? "llvmpipe" : "softpipe") << " triangle " << n
                                  << " pixel (" << px << ", " << py << ")";
          if (bound > 0.0) worst.ratio = std::max(worst.ratio, error / bound);
        }
        if (weight_sum <= 1.0 + 1e-9)
          worst.relative = std::max(worst.relative, bound / std::fabs(exact));
        ++worst.fragments;
      }
  }
  return worst;
}

TEST(PlaneSetup, BoundsBothBackendsEvaluationsOnOrdinaryTriangles) {
  const Worst w = check_triangles(false);
  EXPECT_GT(w.fragments, 100000u);
  EXPECT_GT(w.ratio, 0.0);  // the backends' planes are not exact, so the test has teeth
}

TEST(PlaneSetup, BoundsBothBackendsEvaluationsOnSlivers) {
  const Worst w = check_triangles(true);
  EXPECT_GT(w.fragments, 10000u);
  EXPECT_GT(w.ratio, 0.0);
}

TEST(PlaneSetup, IsInfiniteOnlyWhereTheAreaIsWithinItsRounding) {
  std::array<Corner, 3> c{{{10.0f, 10.0f, 0.5f, 1.0f},
                           {20.0f, 20.0f, 0.5f, 1.0f},
                           {30.0f, 30.0f, 0.5f, 1.0f}}};  // collinear: no area at all
  EXPECT_TRUE(std::isinf(plane_evaluation_error(triangle_of(c), {1.0, 1.0, 1.0}, true).fixed));
  c[2].y = 30.01f;  // a sliver a few thousandths of a pixel wide
  const PlaneError sliver = plane_evaluation_error(triangle_of(c), {1.0, 1.0, 1.0}, true);
  EXPECT_TRUE(std::isfinite(sliver.fixed));
  EXPECT_TRUE(std::isfinite(sliver.per_weight));
}

}  // namespace
}  // namespace shadecheck::reference
