// Rasterizer: GL's triangle coverage and depth test as Mesa's software drivers apply them, so
// that the reference's covered pixels are the backend's, pixel for pixel.
//
// Pipeline (what Mesa's draw module and rasterizers do, in the same float arithmetic):
//  1. Clip space: gl_Position as the vertex shader writes it (the caller computes it in fp32).
//  2. Clipping to the view volume -w <= x, y, z <= w with no guard band, as the draw module does
//     it for both drivers (reference/clip.h): triangles wholly inside pass through untouched;
//     others are clipped (Sutherland-Hodgman, in draw's plane order and float arithmetic) and
//     fanned as draw's emit_poly fans them, each new vertex keeping its weights over the source
//     triangle's vertices (clip space is linear in the attributes, so this is exact).
//  3. Perspective divide by multiplying with 1/w, viewport transform x_w = x_ndc * W/2 + W/2,
//     y_w = y_ndc * H/2 + H/2 (GL window coordinates: origin at the bottom-left, y up), and
//     z_w = z_ndc * 0.5 + 0.5 (depth range [0, 1]), all in float.
//  4. Coverage, sampled at pixel centres (x + 0.5, y + 0.5):
//     EdgeFunction (llvmpipe, lp_setup_tri.c): vertices snapped to 1/2^subpixel_bits of a pixel by
//       round-to-nearest-even of (x_w - 0.5) * 2^bits; 64-bit integer edge functions; a centre
//       exactly on an edge is covered only for the edges of the fill convention. In GL window
//       coordinates (y up) those are
//         'left' edges: non-horizontal edges with the triangle's interior on their +x side, and
//         'top' edges: horizontal edges with the interior on their +y side.
//       That is D3D's top-left rule with "top" meaning towards row 0, which in GL's bottom-left
//       origin is the edge that looks like the bottom one. Seen on llvmpipe 22.3 (OSMesa,
//       RGBA32F framebuffer object and window buffer alike): of a triangle (1.5,1.5), (6.5,1.5),
//       (1.5,6.5) on 8x8, row 1 and column 1 are covered and the hypotenuse's centres are not.
//     Scanline (softpipe, sp_setup.c): no snapping at all (softpipe advertises 4 subpixel bits,
//       but its triangle setup walks float edges); rows whose centre lies in [y_min, y_max) and,
//       per row, pixels whose centre lies in (x_left, x_right] as computed by softpipe's float
//       edge walk. So bottom and right edges are inclusive; top and left ones are not.
//     Both were checked against Mesa 22.3 through OSMesa on the chapter's six scenes (and the
//       cube and sphere at 28 rotations): identical coverage, pixel for pixel.
//  5. Depth: window z interpolated linearly in screen space at the pixel centre, quantised to the
//     depth buffer's format, tested GL_LESS against a buffer cleared to 1.0. Triangles are drawn
//     in index order, so at equal depth the first drawn wins.
//  6. Culling (RasterizerOptions::cull_face, GL_CCW front): decided per rasterised triangle from
//     the signed area the driver uses, llvmpipe's snapped fixed-point one, softpipe's float one;
//     a triangle of zero area is dropped either way.
//
// Pixel rows are GL's: y = 0 is the bottom row (glReadPixels order).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace shadecheck::reference {

enum class CoverageRule { EdgeFunction, Scanline };
enum class DepthFormat { Float32, Unorm24, Unorm16 };

struct RasterizerOptions {
  int width = 400;
  int height = 400;
  int subpixel_bits = 8;  // EdgeFunction only: llvmpipe uses 8
  CoverageRule coverage = CoverageRule::EdgeFunction;
  DepthFormat depth_format = DepthFormat::Float32;
  bool fused_viewport = false;         // x_ndc * scale + translate as one FMA
  double depth_tie_epsilon = 0x1p-18;  // depth differences below this are "near ties"
  scene::CullFace cull_face = scene::CullFace::None;  // glCullFace, with glFrontFace(GL_CCW)
  // The depth test eight fragments at a time where its outcome is plain (the same hits; tests
  // compare the two).
  bool batched_depth = true;
};

// Rasterizer options for the backends the project runs: llvmpipe (8 subpixel bits, edge
// functions) and softpipe (float scanline).
RasterizerOptions llvmpipe_rasterizer(int width, int height);
RasterizerOptions softpipe_rasterizer(int width, int height);

// A vertex after clipping, in window coordinates, with its weights over the source triangle.
struct WindowVertex {
  float x = 0, y = 0, z = 0;        // window coordinates
  float inv_w = 1;                  // 1 / w_clip
  std::array<double, 3> weights{};  // over the source triangle's three vertices
  // How far the backend's window x and y may be from these (coverage_band.h): its gl_Position
  // is within the vertex stage's bound of the reference's, and its divide and viewport
  // transform round in their own order.
  float error_x = 0, error_y = 0;
  // How far, relatively, the backend's 1/w may be from inv_w: its w within the vertex stage's
  // bound of the reference's, and a reciprocal of its own (to 2.5 ULP, against inv_w's 0.5).
  float error_inv_w = 0;
};

struct RasterTriangle {
  std::uint32_t source = 0;  // index of the triangle in the index buffer (draw order)
  bool clipped = false;      // produced by clipping (its vertices are new)
  std::array<WindowVertex, 3> v{};
  // Screen-linear barycentrics: lambda_i(x, y) = lambda[i].x + lambda[i].y * x + lambda[i].z * y,
  // from the unsnapped float window coordinates (Mesa's interpolation setup uses those too).
  std::array<glm::dvec3, 3> lambda{};
  // A bound on how far a backend's fp32 depth at a fragment of this triangle may be from the
  // reference's: plane coefficients set up and evaluated in float (depth_error in rasterizer.cpp).
  double depth_error = 0.0;
};

struct FragmentWeights {
  std::array<double, 3> linear{};       // screen-linear, over the RasterTriangle's vertices
  std::array<double, 3> perspective{};  // perspective-correct, over the RasterTriangle's vertices
  std::array<double, 3> source{};       // perspective-correct, over the source triangle's vertices
};

enum PixelFlags : std::uint8_t {
  kDepthNearTie = 1,  // another fragment's depth was within depth_tie_epsilon of the winner's
};

struct PixelHit {
  std::int32_t triangle = -1;  // index into Rasterizer::triangles(); -1: nothing drawn
  // The nearest fragment of another triangle whose depth is within both triangles' depth_error
  // of the winner's: which of the two passes GL_LESS is the backend's arithmetic's to decide.
  std::int32_t rival = -1;
  double depth = 1.0;  // quantised window z (the depth buffer's content)
  double rival_depth = 1.0;
  std::uint16_t fragments = 0;  // fragments generated here (before the depth test)
  std::uint8_t flags = 0;
};

// Every pixel's hit, y * width + x, a plane per field of PixelHit: the batched depth test reads
// eight pixels' winners and depths as vectors, and a row's reader scans its winners alone.
class HitPlanes {
 public:
  // Pointers to each plane from pixel `first` on (a row's, for its one writer).
  struct At {
    std::int32_t* triangle;
    std::int32_t* rival;
    double* depth;
    double* rival_depth;
    std::uint16_t* fragments;
    std::uint8_t* flags;
    PixelHit get(std::size_t i) const {
      return hit(triangle, rival, depth, rival_depth, fragments, flags, i);
    }
    void set(std::size_t i, const PixelHit& h) const;
  };

  std::size_t size() const { return triangle_.size(); }
  void assign(std::size_t pixels);  // every hit the clear's
  void clear(std::size_t first, std::size_t end);
  At at(std::size_t first) {
    return {triangle_.data() + first,    rival_.data() + first,     depth_.data() + first,
            rival_depth_.data() + first, fragments_.data() + first, flags_.data() + first};
  }
  PixelHit get(std::size_t i) const {
    return hit(triangle_.data(), rival_.data(), depth_.data(), rival_depth_.data(),
               fragments_.data(), flags_.data(), i);
  }
  const std::int32_t* triangles() const { return triangle_.data(); }

 private:
  // A rival's depth is read only where there is a rival (test_fragment()), so the clear leaves
  // that plane as it was, and a pixel without a rival reads the clear's 1.0.
  static PixelHit hit(const std::int32_t* triangle, const std::int32_t* rival, const double* depth,
                      const double* rival_depth, const std::uint16_t* fragments,
                      const std::uint8_t* flags, std::size_t i) {
    return {triangle[i],  rival[i],
            depth[i],     rival[i] >= 0 ? rival_depth[i] : PixelHit{}.rival_depth,
            fragments[i], flags[i]};
  }

  std::vector<std::int32_t> triangle_, rival_;
  std::vector<double> depth_, rival_depth_;
  std::vector<std::uint16_t> fragments_;
  std::vector<std::uint8_t> flags_;
};

class CoverageBand;

class Rasterizer {
 public:
  explicit Rasterizer(const RasterizerOptions& options);

  const RasterizerOptions& options() const { return options_; }
  // Depth 1.0 and nothing drawn, as glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT) leaves it.
  void clear();
  // New options (e.g. another canvas size) and no triangles; buffers are reused, not reallocated.
  // At the same canvas size each row's hits are cleared by whoever next covers it (cover_rows):
  // read them after draw(), or call clear().
  void reset(const RasterizerOptions& options);
  // glDrawElements(GL_TRIANGLES): gl_Position per vertex, indices in draw order.
  // `threads` share the rows (blocks of 16, round robin), each drawing every triangle in order
  // over its rows: a pixel sees its fragments in draw order whatever the count, so the hits are
  // the same. Every share is done when draw returns.
  void draw(std::span<const glm::vec4> clip_positions, std::span<const std::uint32_t> indices,
            unsigned threads = 1, std::span<const glm::vec4> clip_errors = {});
  // draw() in two steps, for a reader that wants each block of rows drawn just before it reads
  // it, while the hits are in cache: the triangles' setup (clipping, window coordinates, edges),
  // then the coverage and depth test of rows [y_begin, y_end) by every triangle added and not yet
  // drawn there. Threads may cover disjoint rows at once; a row is read after it is covered.
  // `clip_errors`, one per position where given, bound how far the backend's gl_Position may be
  // from each (WindowVertex::error_x, error_y; none: the backend's are the same).
  void add_triangles(std::span<const glm::vec4> clip_positions,
                     std::span<const std::uint32_t> indices,
                     std::span<const glm::vec4> clip_errors = {});
  void cover_rows(int y_begin, int y_end);

  const std::vector<RasterTriangle>& triangles() const { return triangles_; }
  PixelHit hit(int x, int y) const {
    return hits_.get(static_cast<std::size_t>(y) * static_cast<std::size_t>(options_.width) +
                     static_cast<std::size_t>(x));
  }
  PixelHit hit(std::size_t pixel) const { return hits_.get(pixel); }
  std::size_t pixels() const { return hits_.size(); }
  // Per pixel (y * width + x), the index in triangles() of the fragment that won; -1: none.
  const std::int32_t* winners() const { return hits_.triangles(); }
  // Every pixel's hit, copied (for tests and studies; a reader of rows takes winners()).
  std::vector<PixelHit> all_hits() const;
  // The pixels of row y the last draw reached, [first, second): every hit outside is the clear's,
  // so a reader of the row skips them and clear() rewrites only these.
  std::pair<int, int> written(int y) const { return written_[static_cast<std::size_t>(y)]; }
  // Why triangles were dropped (non-finite positions, nothing left after clipping is not listed).
  const std::vector<std::string>& messages() const { return messages_; }

  // At each pixel given (y * width + x) that has a rival, the rival wins instead: the other
  // answer GL leaves a backend whose depth arithmetic cannot order the two. Returns how many.
  std::size_t take_rivals(std::span<const std::size_t> pixels);
  // The fragment of triangle `triangle` (an index into triangles(); -1: none, the clear's colour)
  // wins pixel `pixel` (y * width + x) instead, whether or not it covers it: one of the answers
  // GL leaves the backend (coverage_band.h). Its depth is the triangle's plane there.
  void set_winner(std::size_t pixel, std::int32_t triangle);
  // Window z of triangle `triangle`'s plane at pixel (x, y)'s centre, quantised to the depth
  // buffer's format.
  double depth_at(std::int32_t triangle, int x, int y) const;

  // Weights at window position (x, y), e.g. a pixel centre (px + 0.5, py + 0.5).
  static FragmentWeights weights_at(const RasterTriangle& triangle, double x, double y);

 private:
  friend class CoverageBand;  // reads the coverage set-up, and sets up the backend's other answers
  // What a triangle's coverage of any one row needs, set up once (add_triangles).
  struct TriangleCoverage {
    int y_begin = 0, y_end = 0;  // the rows it may cover (none when culled or of no area)
    // EdgeFunction: the half-edge functions and the pixel columns of the snapped bounding box.
    std::int64_t c[3]{}, dcdx[3]{}, dcdy[3]{};
    int x_first = 0, x_last = -1;
    // Scanline: the lower and upper part, each a left and a right edge from row sy on.
    struct Part {
      int sy = 0, lines = 0;
      float left_sx = 0, left_dxdy = 0, right_sx = 0, right_dxdy = 0;
    } parts[2];
  };
  TriangleCoverage edge_function_setup(const RasterTriangle& triangle) const;
  // The same from vertices already snapped to the subpixel grid.
  TriangleCoverage edge_function_setup(std::array<std::int64_t, 3> x,
                                       std::array<std::int64_t, 3> y) const;
  TriangleCoverage scanline_setup(const RasterTriangle& triangle) const;
  // Row y's run of pixels [first, end) of a triangle (of a part of it: false if y is not its).
  void edge_function_run(const TriangleCoverage& t, int y, int& first, int& end) const;
  bool scanline_run(const TriangleCoverage::Part& p, int y, int& first, int& end) const;
  // The fragments of one row, x in [x_begin, x_end): depth, depth test, rivals.
  void span(std::uint32_t index, int y, int x_begin, int x_end);
  bool culled(bool counter_clockwise) const;
  void clear_row(std::size_t y);
  // Sets up the triangle's barycentric planes, depth error and coverage, and appends it to the
  // triangles drawn in order.
  void add_triangle(RasterTriangle& triangle);

  RasterizerOptions options_;
  std::vector<RasterTriangle> triangles_;
  double largest_depth_error_ = 0.0;  // over triangles_
  HitPlanes hits_;
  std::vector<TriangleCoverage> coverage_;    // per triangle
  std::vector<std::pair<int, int>> written_;  // per row, see written(); empty: first >= second
  // Per row: triangles_[0, n) are drawn into it; kStaleRow: it holds the hits of the draw before
  // reset(), for cover_rows() to clear.
  static constexpr std::uint32_t kStaleRow = UINT32_MAX;
  std::vector<std::uint32_t> row_drawn_;
  std::vector<std::string> messages_;
  // add_triangles()'s per vertex: the window position, and the planes it is outside of
  // (kNotFinite for a position that is not finite).
  std::vector<WindowVertex> window_;
  std::vector<unsigned> outside_;
  static constexpr unsigned kNotFinite = ~0U;
};

}  // namespace shadecheck::reference
