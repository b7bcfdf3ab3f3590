// Coverage as Mesa applies it. The expected patterns of the small triangles are what llvmpipe and
// softpipe (Mesa 22.3, OSMesa, RGBA32F framebuffer object) drew for the same vertices.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>

#include "reference/rasterizer.h"

namespace shadecheck::reference {
namespace {

// Clip-space positions (w = 1) for window positions on a width x height canvas.
std::vector<glm::vec4> from_window(const std::vector<glm::dvec2>& points, int width, int height,
                                   double z = 0.0) {
  std::vector<glm::vec4> clip;
  for (const glm::dvec2& p : points)
    clip.emplace_back(static_cast<float>(p.x * 2.0 / width - 1.0),
                      static_cast<float>(p.y * 2.0 / height - 1.0), static_cast<float>(z), 1.0f);
  return clip;
}

// Fragment counts, top row first (so the strings read like the picture).
std::vector<std::string> picture(const Rasterizer& r) {
  std::vector<std::string> rows;
  for (int y = r.options().height - 1; y >= 0; --y) {
    std::string row;
    for (int x = 0; x < r.options().width; ++x)
      row += static_cast<char>('0' + r.hit(x, y).fragments);
    rows.push_back(row);
  }
  return rows;
}

Rasterizer draw_window(CoverageRule rule, const std::vector<glm::dvec2>& points, int size = 8) {
  RasterizerOptions o = rule == CoverageRule::EdgeFunction ? llvmpipe_rasterizer(size, size)
                                                           : softpipe_rasterizer(size, size);
  Rasterizer r(o);
  std::vector<std::uint32_t> indices;
  for (std::size_t i = 0; i < points.size(); ++i) indices.push_back(static_cast<std::uint32_t>(i));
  r.draw(from_window(points, size, size), indices);
  return r;
}

const std::vector<glm::dvec2> kLowerLeft = {{1.5, 1.5}, {6.5, 1.5}, {1.5, 6.5}};
const std::vector<glm::dvec2> kUpperRight = {{6.5, 6.5}, {1.5, 6.5}, {6.5, 1.5}};

TEST(ReferenceRasterizer, LlvmpipeTriangleCoversKnownPixels) {
  // Edges through pixel centres: the bottom (interior above) and left edges are drawn, the
  // hypotenuse is not.
  const std::vector<std::string> expected = {"00000000", "00000000", "01000000", "01100000",
                                             "01110000", "01111000", "01111100", "00000000"};
  EXPECT_EQ(picture(draw_window(CoverageRule::EdgeFunction, kLowerLeft)), expected);
}

TEST(ReferenceRasterizer, LlvmpipeFillConventionOnTheOppositeEdges) {
  // Top and right edges are not drawn; the hypotenuse, a left edge here, is.
  const std::vector<std::string> expected = {"00000000", "00000000", "00111100", "00011100",
                                             "00001100", "00000100", "00000000", "00000000"};
  EXPECT_EQ(picture(draw_window(CoverageRule::EdgeFunction, kUpperRight)), expected);
}

TEST(ReferenceRasterizer, WindingDoesNotChangeCoverage) {
  const std::vector<glm::dvec2> reversed = {kLowerLeft[0], kLowerLeft[2], kLowerLeft[1]};
  for (CoverageRule rule : {CoverageRule::EdgeFunction, CoverageRule::Scanline})
    EXPECT_EQ(picture(draw_window(rule, reversed)), picture(draw_window(rule, kLowerLeft)));
}

TEST(ReferenceRasterizer, SoftpipeScanlineCoversKnownPixels) {
  // softpipe draws bottom and right edges, not left and top ones.
  const std::vector<std::string> lower = {"00000000", "00000000", "00100000", "00110000",
                                          "00111000", "00111100", "00111110", "00000000"};
  const std::vector<std::string> upper = {"00000000", "00000000", "00011110", "00001110",
                                          "00000110", "00000010", "00000000", "00000000"};
  EXPECT_EQ(picture(draw_window(CoverageRule::Scanline, kLowerLeft)), lower);
  EXPECT_EQ(picture(draw_window(CoverageRule::Scanline, kUpperRight)), upper);
}

TEST(ReferenceRasterizer, SharedEdgeThroughPixelCentresCoversEachPixelOnce) {
  // Two triangles sharing the diagonal of the square (0.5, 0.5)-(7.5, 7.5), which passes through
  // the centre of every pixel (i, i).
  const std::vector<glm::dvec2> square = {{0.5, 0.5}, {7.5, 0.5}, {7.5, 7.5},
                                          {0.5, 0.5}, {7.5, 7.5}, {0.5, 7.5}};
  for (CoverageRule rule : {CoverageRule::EdgeFunction, CoverageRule::Scanline}) {
    const Rasterizer r = draw_window(rule, square);
    int covered = 0;
    for (const PixelHit& h : r.all_hits()) {
      EXPECT_LE(h.fragments, 1);
      covered += h.fragments;
    }
    EXPECT_EQ(covered, 49);  // 7 x 7: one of each pair of opposite edges is drawn
    for (int i = 0; i < 7; ++i)
      EXPECT_EQ(r.hit(rule == CoverageRule::EdgeFunction ? i : i + 1, i).fragments, 1);
  }
}

TEST(ReferenceRasterizer, FullScreenQuadCoversEveryPixelOnce) {
  for (int size : {8, 400}) {
    const double s = size;
    const std::vector<glm::dvec2> quad = {{0, 0}, {s, 0}, {s, s}, {0, 0}, {s, s}, {0, s}};
    for (CoverageRule rule : {CoverageRule::EdgeFunction, CoverageRule::Scanline}) {
      const Rasterizer r = draw_window(rule, quad, size);
      for (const PixelHit& h : r.all_hits()) ASSERT_EQ(h.fragments, 1) << "size " << size;
    }
  }
}

TEST(ReferenceRasterizer, JitteredMeshIsWatertight) {
  // A 9 x 9 grid of jittered vertices (some on pixel centres, some on pixel corners) spanning
  // the canvas: every pixel is covered by exactly one triangle.
  const int size = 64, n = 9;
  std::uint32_t state = 12345;
  auto jitter = [&]() {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 29) * 0.5 -
           2.0;  // multiples of 0.5 in [-2, 1.5]: no fold-overs
  };
  std::vector<glm::dvec2> grid;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const bool border_x = i == 0 || i == n - 1, border_y = j == 0 || j == n - 1;
      grid.emplace_back(i * size / (n - 1.0) + (border_x ? 0.0 : jitter()),
                        j * size / (n - 1.0) + (border_y ? 0.0 : jitter()));
    }
  std::vector<glm::dvec2> points;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const auto p = [&](int a, int b) { return grid[static_cast<std::size_t>(b * n + a)]; };
      if ((i + j) % 2 == 0) {
        for (auto v :
             {p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j), p(i + 1, j + 1), p(i, j + 1)})
          points.push_back(v);
      } else {
        for (auto v :
             {p(i, j), p(i + 1, j), p(i, j + 1), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)})
          points.push_back(v);
      }
    }
  const Rasterizer r = draw_window(CoverageRule::EdgeFunction, points, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) ASSERT_EQ(r.hit(x, y).fragments, 1) << x << "," << y;
}

// A ground quad y = -1 seen from the origin with perspective(90, 1, 1, 100); t = (-z - 2) / 4.
struct Ground {
  std::vector<glm::vec4> clip;
  std::vector<double> t;
  std::vector<std::uint32_t> indices = {0, 1, 2, 0, 2, 3};
};

Ground ground(double z_near, double z_far) {
  const glm::dmat4 p = glm::perspective(glm::radians(90.0), 1.0, 1.0, 100.0);
  Ground g;
  for (glm::dvec3 v : {glm::dvec3(-1, -1, z_near), glm::dvec3(1, -1, z_near),
                       glm::dvec3(1, -1, z_far), glm::dvec3(-1, -1, z_far)}) {
    g.clip.push_back(glm::vec4(p * glm::dvec4(v, 1.0)));
    g.t.push_back((-v.z - 2.0) / 4.0);
  }
  return g;
}

// The analytic t at a pixel centre: the ray (x_ndc, y_ndc, -1) meets y = -1 at z = 1 / y_ndc.
double analytic_t(int x, int y, int size) {
  const double yn = (y + 0.5) * 2.0 / size - 1.0;
  (void)x;
  return (-1.0 / yn - 2.0) / 4.0;
}

TEST(ReferenceRasterizer, PerspectiveCorrectInterpolationMatchesTheGeometry) {
  const int size = 64;
  const Ground g = ground(-2.0, -6.0);
  Rasterizer r(llvmpipe_rasterizer(size, size));
  r.draw(g.clip, g.indices);
  double largest_linear_gap = 0.0;
  int covered = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const PixelHit& h = r.hit(x, y);
      if (h.triangle < 0) continue;
      ++covered;
      const RasterTriangle& tri = r.triangles()[static_cast<std::size_t>(h.triangle)];
      const FragmentWeights w = Rasterizer::weights_at(tri, x + 0.5, y + 0.5);
      const std::size_t first = 3 * tri.source;
      double persp = 0.0, linear = 0.0;
      for (std::size_t k = 0; k < 3; ++k) {
        persp += w.source[k] * g.t[g.indices[first + k]];
        linear += w.linear[k] * g.t[g.indices[first + k]];
      }
      ASSERT_NEAR(persp, analytic_t(x, y, size), 1e-5) << x << "," << y;
      largest_linear_gap = std::max(largest_linear_gap, std::fabs(linear - persp));
    }
  EXPECT_GT(covered, 100);
  EXPECT_GT(largest_linear_gap, 0.05);  // screen-linear interpolation would be visibly wrong
}

TEST(ReferenceRasterizer, ClipsTrianglesCrossingTheNearPlane) {
  // The ground now runs from behind the eye (z = +5) to z = -50: the near plane cuts it.
  const int size = 64;
  const Ground g = ground(5.0, -50.0);
  Rasterizer r(llvmpipe_rasterizer(size, size));
  r.draw(g.clip, g.indices);
  EXPECT_TRUE(r.messages().empty());
  bool any_clipped = false;
  int covered = 0;
  for (const RasterTriangle& tri : r.triangles()) any_clipped = any_clipped || tri.clipped;
  EXPECT_TRUE(any_clipped);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const PixelHit& h = r.hit(x, y);
      if (h.triangle < 0) continue;
      ++covered;
      EXPECT_LT(y, size / 2);  // only below the horizon
      const RasterTriangle& tri = r.triangles()[static_cast<std::size_t>(h.triangle)];
      const FragmentWeights w = Rasterizer::weights_at(tri, x + 0.5, y + 0.5);
      double t = 0.0;
      for (std::size_t k = 0; k < 3; ++k) t += w.source[k] * g.t[g.indices[3 * tri.source + k]];
      EXPECT_NEAR(t, analytic_t(x, y, size), 2e-4 * std::max(1.0, std::fabs(t))) << x << "," << y;
      EXPECT_GE(h.depth, 0.0);
    }
  EXPECT_GT(covered, 500);
}

// A triangle inside the view volume skips the clipper and takes its corners' window positions
// as they were worked out once per vertex; a clipped one keeps its inside corners and converts
// them itself. Both must give the same bits for a corner they share.
TEST(ReferenceRasterizer, ASharedCornerIsTheSameInsideAndClippedTriangles) {
  Rasterizer r(llvmpipe_rasterizer(64, 64));
  const std::vector<glm::vec4> clip = {{-0.53f, -0.41f, 0.17f, 1.3f},
                                       {0.61f, -0.37f, -0.23f, 0.9f},
                                       {0.07f, 0.59f, 0.31f, 1.1f},
                                       {0.1f, 0.3f, -3.0f, 1.0f}};
  const std::vector<std::uint32_t> indices = {0, 1, 2, 0, 1,
                                              3, 0, 1, 9};  // inside, crossing the near plane, bad
  r.draw(clip, indices);
  ASSERT_FALSE(r.messages().empty());
  EXPECT_NE(r.messages()[0].find("triangle 2: index 9 out of range"), std::string::npos);
  const RasterTriangle& inside = r.triangles().front();
  ASSERT_EQ(inside.source, 0u);
  EXPECT_FALSE(inside.clipped);
  int shared = 0;
  for (const RasterTriangle& t : r.triangles()) {
    if (t.source != 1) continue;
    EXPECT_TRUE(t.clipped);
    for (const WindowVertex& v : t.v)
      for (std::size_t k = 0; k < 2;
           ++k) {  // corners 0 and 1 of both triangles are vertices 0 and 1
        if (v.weights[k] != 1.0) continue;
        ++shared;
        EXPECT_EQ(v.x, inside.v[k].x);
        EXPECT_EQ(v.y, inside.v[k].y);
        EXPECT_EQ(v.z, inside.v[k].z);
        EXPECT_EQ(v.inv_w, inside.v[k].inv_w);
      }
  }
  EXPECT_GE(shared, 2);
}

TEST(ReferenceRasterizer, DepthTestKeepsTheNearerAndTheFirstDrawnOnTies) {
  const std::vector<glm::dvec2> quad = {{0, 0}, {8, 0}, {8, 8}, {0, 0}, {8, 8}, {0, 8}};
  std::vector<glm::vec4> clip = from_window(quad, 8, 8, 0.5);
  const std::vector<glm::vec4> nearer = from_window(quad, 8, 8, -0.5);
  clip.insert(clip.end(), nearer.begin(), nearer.end());
  clip.insert(clip.end(), nearer.begin(), nearer.end());  // the same depth again
  std::vector<std::uint32_t> indices;
  for (std::uint32_t i = 0; i < 18; ++i) indices.push_back(i);
  Rasterizer r(llvmpipe_rasterizer(8, 8));
  r.draw(clip, indices);
  for (const PixelHit& h : r.all_hits()) {
    EXPECT_EQ(h.fragments, 3);
    EXPECT_EQ(r.triangles()[static_cast<std::size_t>(h.triangle)].source / 2,
              1u);  // the second quad
    EXPECT_DOUBLE_EQ(h.depth, 0.25);
    EXPECT_TRUE(h.flags & kDepthNearTie);
  }
}

TEST(ReferenceRasterizer, FragmentsCloserThanTheBackendsDepthErrorAreRivals) {
  // Two full-canvas quads: one 1e-7 nearer than the other (within fp32 depth arithmetic of the
  // backend), then one 1e-3 nearer (clearly ordered).
  const std::vector<glm::dvec2> quad = {{0, 0}, {8, 0}, {8, 8}, {0, 0}, {8, 8}, {0, 8}};
  auto draw_pair = [&](double gap, bool take_rivals) {
    std::vector<glm::vec4> clip = from_window(quad, 8, 8, 0.5);
    const std::vector<glm::vec4> nearer = from_window(quad, 8, 8, 0.5 - gap);
    clip.insert(clip.end(), nearer.begin(), nearer.end());
    std::vector<std::uint32_t> indices;
    for (std::uint32_t i = 0; i < 12; ++i) indices.push_back(i);
    Rasterizer r(llvmpipe_rasterizer(8, 8));
    r.draw(clip, indices);
    if (take_rivals) {
      std::vector<std::size_t> all(r.pixels());
      for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
      EXPECT_EQ(r.take_rivals(all), gap < 1e-6 ? all.size() : 0u);
    }
    return r;
  };
  const Rasterizer close = draw_pair(2e-7, false);
  for (const PixelHit& h : close.all_hits()) {
    EXPECT_EQ(close.triangles()[static_cast<std::size_t>(h.triangle)].source / 2,
              1u);  // the nearer quad wins
    ASSERT_GE(h.rival, 0);
    EXPECT_EQ(close.triangles()[static_cast<std::size_t>(h.rival)].source / 2, 0u);
    EXPECT_GT(h.rival_depth, h.depth);
  }
  const Rasterizer swapped = draw_pair(2e-7, true);
  for (const PixelHit& h : swapped.all_hits())
    EXPECT_EQ(swapped.triangles()[static_cast<std::size_t>(h.triangle)].source / 2, 0u);
  const Rasterizer apart = draw_pair(1e-3, true);
  for (const PixelHit& h : apart.all_hits()) {
    EXPECT_EQ(h.rival, -1);
    EXPECT_EQ(apart.triangles()[static_cast<std::size_t>(h.triangle)].source / 2, 1u);
  }
}

TEST(ReferenceRasterizer, BackFacesAreNotCulledByDefaultAndBadInputIsReported) {
  const std::vector<glm::dvec2> clockwise = {{1, 1}, {1, 7}, {7, 1}};
  EXPECT_GT(draw_window(CoverageRule::EdgeFunction, clockwise).hit(2, 2).fragments, 0);
  Rasterizer r(llvmpipe_rasterizer(8, 8));
  const std::vector<glm::vec4> bad = {{0, 0, 0, 1}, {NAN, 0, 0, 1}, {1, 1, 0, 1}};
  const std::vector<std::uint32_t> indices = {0, 1, 2};
  r.draw(bad, indices);
  ASSERT_EQ(r.messages().size(), 1u);
  EXPECT_NE(r.messages()[0].find("non-finite"), std::string::npos);
}

// llvmpipe's rule as lp_setup_tri.c states it, one pixel at a time: snap to 1/256, orient
// counter-clockwise, a pixel centre is inside when all three biased half-edge functions are > 0.
bool llvmpipe_covers(const std::vector<glm::dvec2>& tri, int px, int py) {
  std::int64_t x[3], y[3];
  for (int k = 0; k < 3; ++k) {
    // The window coordinate the rasterizer sees is the float it computes from clip space; these
    // points are exact in float at multiples of 1/256 within the canvas.
    x[k] = static_cast<std::int64_t>(
        std::nearbyint((tri[static_cast<std::size_t>(k)].x - 0.5) * 256.0));
    y[k] = static_cast<std::int64_t>(
        std::nearbyint((tri[static_cast<std::size_t>(k)].y - 0.5) * 256.0));
  }
  const std::int64_t area = (x[0] - x[1]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[0] - y[1]);
  if (area == 0) return false;
  if (area < 0) {
    std::swap(x[0], x[1]);
    std::swap(y[0], y[1]);
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const std::int64_t dcdx = y[i] - y[j], dcdy = x[i] - x[j];
    std::int64_t c = dcdx * x[i] - dcdy * y[i];
    if (dcdx < 0 || (dcdx == 0 && dcdy > 0)) c += 1;
    if (c - dcdx * (std::int64_t{px} << 8) + dcdy * (std::int64_t{py} << 8) <= 0) return false;
  }
  return true;
}

TEST(ReferenceRasterizer, EdgeFunctionRunsAreThePixelsTheHalfEdgeTestAccepts) {
  // The rasterizer finds each row's run by division; here every pixel is tested on its own, for
  // triangles of every orientation, thin slivers included. Inside the canvas, so that nothing
  // is clipped (a clipped triangle is drawn as other, snapped, triangles).
  const int size = 32;
  std::uint32_t state = 2024;
  auto coordinate = [&]() {  // multiples of 1/256 in [0, 32): exact in float, in clip space too
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 19) / 256.0;
  };
  int covered = 0;
  for (int t = 0; t < 400; ++t) {
    std::vector<glm::dvec2> tri = {
        {coordinate(), coordinate()}, {coordinate(), coordinate()}, {coordinate(), coordinate()}};
    if (t % 4 == 0)
      tri[2] = tri[0] + (tri[1] - tri[0]) * 0.5 + glm::dvec2(0.0, 1.0 / 256.0);  // a sliver
    if (t % 4 ==
        1)  // vertices on pixel centres: edges through other centres, where the fill rule decides
      for (auto& v : tri) v = glm::floor(v / 4.0) * 4.0 + 0.5;
    const Rasterizer r = draw_window(CoverageRule::EdgeFunction, tri, size);
    for (int py = 0; py < size; ++py)
      for (int px = 0; px < size; ++px) {
        const bool expected = llvmpipe_covers(tri, px, py);
        covered += expected;
        ASSERT_EQ(r.hit(px, py).fragments, expected ? 1 : 0)
            << "triangle " << t << " pixel " << px << "," << py;
      }
  }
  EXPECT_GT(covered, 10000);  // the triangles do cover pixels
}

TEST(ReferenceRasterizer, ResetToAnotherShapeOfAsManyPixelsLeavesNothingBehind) {
  // clear() resets only the pixels the last draw wrote in each row: after 16 x 4 becomes 4 x 16
  // those rows are elsewhere, and no hit of the old draw may survive.
  Rasterizer r(llvmpipe_rasterizer(16, 4));
  r.draw(from_window({{0.0, 0.0}, {16.0, 0.0}, {16.0, 4.0}, {0.0, 0.0}, {16.0, 4.0}, {0.0, 4.0}},
                     16, 4),
         std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5});
  ASSERT_GE(r.hit(15, 3).triangle, 0);
  r.reset(llvmpipe_rasterizer(4, 16));
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(r.hit(x, y).triangle, -1) << x << "," << y;
      EXPECT_EQ(r.hit(x, y).fragments, 0) << x << "," << y;
    }
  // And a redraw at the same shape clears what the draw before it wrote.
  r.draw(from_window({{0.0, 0.0}, {4.0, 0.0}, {4.0, 16.0}}, 4, 16),
         std::vector<std::uint32_t>{0, 1, 2});
  r.clear();
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(r.hit(x, y).fragments, 0) << x << "," << y;
  // reset() at the same shape leaves the clearing to the next draw's threads (40 rows: both of
  // two threads have rows): a small triangle after the full quad leaves only its own pixels, as
  // on a fresh rasterizer.
  const auto quad = from_window(
      {{0.0, 0.0}, {4.0, 0.0}, {4.0, 40.0}, {0.0, 0.0}, {4.0, 40.0}, {0.0, 40.0}}, 4, 40);
  const auto small = from_window({{0.0, 0.0}, {2.0, 0.0}, {0.0, 2.0}}, 4, 40);
  Rasterizer fresh(llvmpipe_rasterizer(4, 40)), reused(llvmpipe_rasterizer(4, 40));
  fresh.draw(small, std::vector<std::uint32_t>{0, 1, 2});
  for (unsigned threads : {1U, 2U}) {
    reused.draw(quad, std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}, threads);
    ASSERT_GE(reused.hit(3, 39).triangle, 0);
    reused.reset(llvmpipe_rasterizer(4, 40));
    reused.draw(small, std::vector<std::uint32_t>{0, 1, 2}, threads);
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 4; ++x) {
        EXPECT_EQ(reused.hit(x, y).triangle, fresh.hit(x, y).triangle)
            << x << "," << y << ", " << threads << " threads";
        EXPECT_EQ(reused.hit(x, y).fragments, fresh.hit(x, y).fragments)
            << x << "," << y << ", " << threads << " threads";
      }
  }
}

TEST(ReferenceRasterizer, ThreadsSharingTheRowsAndBatchedDepthTestsGiveTheSameHits) {
  // 300 overlapping triangles at random depths (so the depth test, ties and rivals all happen),
  // some reaching past the canvas, drawn with the scalar depth test on 1 thread and with the
  // batched one on 2 and 3 threads, under both coverage rules and two depth formats: every
  // field of every hit the same, every drawn pixel within its row's written() extent, and a clear
  // afterwards leaves nothing (the extents the threads kept are the whole of what they wrote).
  const int size = 96;
  std::uint32_t state = 777;
  auto next = [&]() {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / 16777216.0;
  };
  std::vector<glm::vec4> clip;
  std::vector<std::uint32_t> indices;
  for (int t = 0; t < 300; ++t) {
    const double z = next() * 0.2 - 0.1;  // close depths: near-ties among neighbours
    for (int k = 0; k < 3; ++k) {
      indices.push_back(static_cast<std::uint32_t>(clip.size()));
      clip.emplace_back(static_cast<float>(next() * 2.4 - 1.2),
                        static_cast<float>(next() * 2.4 - 1.2),
                        static_cast<float>(z + next() * 0.01), 1.0f);
    }
  }
  for (const auto& [rule, format] : {std::pair{CoverageRule::EdgeFunction, DepthFormat::Float32},
                                     std::pair{CoverageRule::Scanline, DepthFormat::Float32},
                                     std::pair{CoverageRule::EdgeFunction, DepthFormat::Unorm24}}) {
    RasterizerOptions o = rule == CoverageRule::EdgeFunction ? llvmpipe_rasterizer(size, size)
                                                             : softpipe_rasterizer(size, size);
    o.depth_format = format;
    RasterizerOptions one_at_a_time = o;  // the scalar depth test, the batches' reference
    one_at_a_time.batched_depth = false;
    Rasterizer one(one_at_a_time);
    one.draw(clip, indices, 1);
    // The batched test on 2 and 3 threads.
    for (const unsigned threads : {2U, 3U}) {
      SCOPED_TRACE(std::to_string(threads) + " threads, rule " +
                   std::to_string(static_cast<int>(rule)) + ", format " +
                   std::to_string(static_cast<int>(format)));
      Rasterizer many(o);
      many.draw(clip, indices, threads);
      ASSERT_EQ(many.triangles().size(), one.triangles().size());
      int rivals = 0;
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
          const PixelHit &a = one.hit(x, y), &b = many.hit(x, y);
          ASSERT_EQ(one.written(y), many.written(y)) << y;
          const auto [first, last] = many.written(y);
          if (x < first || x >= last) {
            ASSERT_EQ(b.fragments, 0) << x << "," << y;
          }
          ASSERT_EQ(a.triangle, b.triangle) << x << "," << y;
          ASSERT_EQ(a.rival, b.rival) << x << "," << y;
          ASSERT_EQ(a.depth, b.depth) << x << "," << y;
          ASSERT_EQ(a.rival_depth, b.rival_depth) << x << "," << y;
          ASSERT_EQ(a.fragments, b.fragments) << x << "," << y;
          ASSERT_EQ(a.flags, b.flags) << x << "," << y;
          rivals += a.rival >= 0;
        }
      EXPECT_GT(rivals, 0);
      many.clear();
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) ASSERT_EQ(many.hit(x, y).fragments, 0) << x << "," << y;
    }
  }
}

}  // namespace
}  // namespace shadecheck::reference
