#include "reference/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

#include <fmt/format.h>

#include "fastpath/batch.h"
#include "fastpath/thread_team.h"
#include "reference/clip.h"
#include "reference/triangle_weights.h"
#include "reference/coverage_band.h"

namespace shadecheck::reference {

RasterizerOptions llvmpipe_rasterizer(int width, int height) {
  RasterizerOptions o;
  o.width = width;
  o.height = height;
  o.subpixel_bits = 8;
  o.coverage = CoverageRule::EdgeFunction;
  return o;
}

RasterizerOptions softpipe_rasterizer(int width, int height) {
  RasterizerOptions o = llvmpipe_rasterizer(width, height);
  o.subpixel_bits = 4;  // softpipe's advertised bits; its float scanline walk does not snap
  o.coverage = CoverageRule::Scanline;
  return o;
}

namespace {

std::array<glm::dvec3, 3> lambda_planes(const std::array<WindowVertex, 3>& v) {
  const double x0 = v[0].x, y0 = v[0].y, x1 = v[1].x, y1 = v[1].y, x2 = v[2].x, y2 = v[2].y;
  const double area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
  if (area == 0.0) {  // degenerate in float yet covering samples after snapping: equal weights
    const glm::dvec3 third(1.0 / 3.0, 0.0, 0.0);
    return {third, third, third};
  }
  return {glm::dvec3(x1 * y2 - x2 * y1, y1 - y2, x2 - x1) / area,
          glm::dvec3(x2 * y0 - x0 * y2, y2 - y0, x0 - x2) / area,
          glm::dvec3(x0 * y1 - x1 * y0, y0 - y1, x1 - x0) / area};
}

// Mesa sets up window z as a plane over the triangle, dz/dx and dz/dy solved from vertex
// differences in float and evaluated at the pixel centre in float. Each rounding is at most
// u = 2^-24 relative; the solve loses the area's condition kappa = (|dx01 dy02| + |dx02 dy01|) /
// |area| and its numerators' own (|dz01 dy02| + |dz02 dy01|) / |area|, and the evaluation sums
// z0 and the slopes times at most the triangle's extent. Eight roundings on each term, times
// kappa, bounds the lot with room to spare.
double depth_error(const std::array<WindowVertex, 3>& v) {
  const double u = 0x1p-24;
  const double dx1 = v[1].x - v[0].x, dy1 = v[1].y - v[0].y, dz1 = v[1].z - v[0].z;
  const double dx2 = v[2].x - v[0].x, dy2 = v[2].y - v[0].y, dz2 = v[2].z - v[0].z;
  const double area = std::fabs(dx1 * dy2 - dx2 * dy1);
  if (area == 0.0) return 0.0;
  const double kappa = (std::fabs(dx1 * dy2) + std::fabs(dx2 * dy1)) / area;
  const double slope_x = (std::fabs(dz1 * dy2) + std::fabs(dz2 * dy1)) / area;
  const double slope_y = (std::fabs(dz1 * dx2) + std::fabs(dz2 * dx1)) / area;
  const double extent =
      std::max({std::fabs(dx1), std::fabs(dx2), std::fabs(dy1), std::fabs(dy2)}) + 1.0;
  const double z = std::max({std::fabs(v[0].z), std::fabs(v[1].z), std::fabs(v[2].z)});
  return 8.0 * u * kappa * (z + (slope_x + slope_y) * extent);
}

// Corner k of a source triangle, over its three vertices.
std::array<double, 3> corner_weights(std::size_t k) {
  return {k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
}

double quantise_depth(double z, DepthFormat format) {
  switch (format) {
    case DepthFormat::Float32:
      return static_cast<double>(static_cast<float>(z));
    case DepthFormat::Unorm24:
      return std::nearbyint(std::clamp(z, 0.0, 1.0) * 16777215.0) / 16777215.0;
    case DepthFormat::Unorm16:
      return std::nearbyint(std::clamp(z, 0.0, 1.0) * 65535.0) / 65535.0;
  }
  return z;
}

// What span() tests a triangle's fragments with.
struct DepthTest {
  const RasterTriangle* triangles = nullptr;
  std::int32_t self = -1;  // the triangle's index
  double depth_error = 0.0, tie_epsilon = 0.0;
  // A winner further than this from the fragment is further than both triangles' depth_error
  // and the near-tie epsilon: the triangle's depth_error plus the largest of any triangle.
  double plain_gap = 0.0;
  DepthFormat format = DepthFormat::Float32;
};

// The depth plane over one row of a triangle's fragments.
struct DepthPlane {
  std::array<glm::dvec3, 3> lambda{};
  double vz[3]{};
  int y = 0;
};

// Window z at pixel x's centre, quantised to the depth buffer's format.
double fragment_depth(const DepthPlane& p, int x, DepthFormat format) {
  const double px = x + 0.5, py = p.y + 0.5;
  double z = 0.0;
  for (std::size_t i = 0; i < 3; ++i)
    z += (p.lambda[i].x + p.lambda[i].y * px + p.lambda[i].z * py) * p.vz[i];
  return quantise_depth(z, format);
}

// One fragment at quantised depth z: GL_LESS against the pixel's winner, and the near ties and
// rivals the pass needs.
void test_fragment(PixelHit& h, double z, const DepthTest& t) {
  if (h.fragments < UINT16_MAX) ++h.fragments;
  if (h.triangle < 0) {  // the first fragment here: nothing to test against or to tie with
    if (z < h.depth) {
      h.depth = z;
      h.triangle = t.self;
    }
    return;
  }
  const auto error_of = [&](std::int32_t i) {
    return t.triangles[static_cast<std::size_t>(i)].depth_error;
  };
  if (std::fabs(z - h.depth) <= t.tie_epsilon) h.flags |= kDepthNearTie;
  const bool unordered =
      h.triangle != t.self && std::fabs(z - h.depth) <= t.depth_error + error_of(h.triangle);
  if (z < h.depth) {  // GL_LESS: at equal depth the first drawn stays
    if (unordered) {
      h.rival = h.triangle;
      h.rival_depth = h.depth;
    } else if (h.rival >= 0 && std::fabs(h.rival_depth - z) > t.depth_error + error_of(h.rival)) {
      h.rival = -1;
      h.rival_depth = 1.0;
    }
    h.depth = z;
    h.triangle = t.self;
  } else if (unordered && (h.rival < 0 || z < h.rival_depth)) {
    h.rival = t.self;
    h.rival_depth = z;
  }
}

// test_fragment() on pixel x of a row's planes.
void test_fragment(const HitPlanes::At& row, std::size_t x, double z, const DepthTest& t) {
  PixelHit h = row.get(x);
  test_fragment(h, z, t);
  row.set(x, h);
}

// The batched depth test (fastpath/batch.h).
#define SHADECHECK_BATCH_KERNEL "reference/depth_batch.inc"
#include "fastpath/batch_kernel.inc"

}  // namespace

void HitPlanes::At::set(std::size_t i, const PixelHit& h) const {
  triangle[i] = h.triangle;
  rival[i] = h.rival;
  depth[i] = h.depth;
  rival_depth[i] = h.rival_depth;
  fragments[i] = h.fragments;
  flags[i] = h.flags;
}

void HitPlanes::assign(std::size_t pixels) {
  const PixelHit c{};
  triangle_.assign(pixels, c.triangle);
  rival_.assign(pixels, c.rival);
  depth_.assign(pixels, c.depth);
  rival_depth_.assign(pixels, c.rival_depth);
  fragments_.assign(pixels, c.fragments);
  flags_.assign(pixels, c.flags);
}

void HitPlanes::clear(std::size_t first, std::size_t end) {
  const PixelHit c{};
  const auto n = static_cast<std::ptrdiff_t>(end - first), f = static_cast<std::ptrdiff_t>(first);
  std::fill_n(triangle_.begin() + f, n, c.triangle);
  std::fill_n(rival_.begin() + f, n, c.rival);
  std::fill_n(depth_.begin() + f, n, c.depth);
  std::fill_n(fragments_.begin() + f, n, c.fragments);  // (not rival_depth_: see get())
  std::fill_n(flags_.begin() + f, n, c.flags);
}

Rasterizer::Rasterizer(const RasterizerOptions& options) : options_(options) { clear(); }

void Rasterizer::reset(const RasterizerOptions& options) {
  // Another canvas shape, even of as many pixels, puts the last draw's rows elsewhere.
  const bool same_shape = options.width == options_.width && options.height == options_.height;
  options_ = options;
  if (!same_shape || hits_.size() == 0) {
    hits_.assign(0);
    clear();
    return;
  }
  triangles_.clear();
  coverage_.clear();
  messages_.clear();
  std::fill(row_drawn_.begin(), row_drawn_.end(), kStaleRow);  // cleared by whoever covers each row
}

void Rasterizer::clear_row(std::size_t y) {
  auto& [first, last] = written_[y];
  const std::size_t row = y * static_cast<std::size_t>(options_.width);
  if (first < last)
    hits_.clear(row + static_cast<std::size_t>(first), row + static_cast<std::size_t>(last));
  written_[y] = {options_.width, 0};
}

void Rasterizer::clear() {
  triangles_.clear();
  coverage_.clear();
  messages_.clear();
  const std::size_t pixels =
      static_cast<std::size_t>(options_.width) * static_cast<std::size_t>(options_.height);
  const auto rows = static_cast<std::size_t>(options_.height);
  if (hits_.size() != pixels || written_.size() != rows) {
    hits_.assign(pixels);
    written_.assign(rows, {options_.width, 0});
  } else {
    for (std::size_t y = 0; y < rows; ++y) clear_row(y);  // elsewhere every hit is the clear's
  }
  row_drawn_.assign(rows, 0);
}

void Rasterizer::add_triangles(std::span<const glm::vec4> clip_positions,
                               std::span<const std::uint32_t> indices,
                               std::span<const glm::vec4> clip_errors) {
  const float w = static_cast<float>(options_.width), h = static_cast<float>(options_.height);
  const float sx = 0.5f * w, tx = 0.5f * w, sy = 0.5f * h, ty = 0.5f * h;
  const bool errors = clip_errors.size() == clip_positions.size();
  auto to_window = [&](const ClipVertex& c, const glm::vec4& clip_error) {
    WindowVertex v;
    if (errors) {
      const glm::vec2 e = window_error(c.clip, clip_error, {sx, sy}, {tx, ty});
      v.error_x = e.x;
      v.error_y = e.y;
    }
    v.error_inv_w = inverse_w_error(c.clip.w, errors ? clip_error.w : 0.0f);
    v.inv_w = 1.0f / c.clip.w;
    const float xn = c.clip.x * v.inv_w, yn = c.clip.y * v.inv_w, zn = c.clip.z * v.inv_w;
    v.x = options_.fused_viewport ? std::fma(xn, sx, tx) : xn * sx + tx;
    v.y = options_.fused_viewport ? std::fma(yn, sy, ty) : yn * sy + ty;
    v.z = options_.fused_viewport ? std::fma(zn, 0.5f, 0.5f) : zn * 0.5f + 0.5f;
    v.weights = c.weights;
    return v;
  };

  // A vertex is shared by several triangles: its window position and the planes it is outside
  // of, once per vertex. A triangle inside all six planes skips the clipper, which would return
  // it as it is.
  window_.resize(clip_positions.size());
  outside_.resize(clip_positions.size());
  for (std::size_t i = 0; i < clip_positions.size(); ++i) {
    const glm::vec4& c = clip_positions[i];
    const bool finite =
        std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w);
    outside_[i] = finite ? outside_planes(c) : kNotFinite;
    if (finite)
      window_[i] = to_window(ClipVertex{c, {}}, errors ? clip_errors[i] : glm::vec4(0.0F));
  }

  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const auto source = static_cast<std::uint32_t>(t / 3);
    const std::size_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
    if (std::max({i0, i1, i2}) < clip_positions.size() &&
        (outside_[i0] | outside_[i1] | outside_[i2]) == 0) {
      RasterTriangle tri;
      tri.source = source;
      tri.v = {window_[i0], window_[i1], window_[i2]};
      for (std::size_t k = 0; k < 3; ++k) tri.v[k].weights = corner_weights(k);
      add_triangle(tri);
      continue;
    }
    std::array<ClipVertex, 3> corners;
    bool finite = true;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t index = indices[t + k];
      if (index >= clip_positions.size()) {
        messages_.push_back(fmt::format("triangle {}: index {} out of range", source, index));
        finite = false;
        break;
      }
      corners[k].clip = clip_positions[index];
      corners[k].weights = corner_weights(k);
      for (int c = 0; c < 4; ++c) finite = finite && std::isfinite(corners[k].clip[c]);
    }
    if (!finite) {
      messages_.push_back(
          fmt::format("triangle {}: non-finite clip-space position, not drawn", source));
      continue;
    }
    const ClippedPolygon poly = clip_to_view_volume(corners);
    std::array<glm::vec4, 3> corner_errors{};
    if (errors)
      for (std::size_t k = 0; k < 3; ++k) corner_errors[k] = clip_errors[indices[t + k]];
    for (int i = 2; i < poly.count; ++i) {
      RasterTriangle tri;
      tri.source = source;
      tri.clipped = poly.clipped;
      // emit_poly's fan (v[i-1], v[i], v[0]): the provoking vertex last, as GL's default asks;
      // an unclipped triangle keeps its own order.
      const auto at = [&](int k) {
        const ClipVertex& c = poly.v[static_cast<std::size_t>(k)];
        return to_window(c, clipped_position_error(c.weights, corner_errors));
      };
      tri.v = poly.clipped ? std::array<WindowVertex, 3>{at(i - 1), at(i), at(0)}
                           : std::array<WindowVertex, 3>{at(0), at(1), at(2)};
      add_triangle(tri);
    }
  }
  largest_depth_error_ = 0.0;
  for (const RasterTriangle& tri : triangles_)
    largest_depth_error_ = std::max(largest_depth_error_, tri.depth_error);
}

void Rasterizer::add_triangle(RasterTriangle& tri) {
  tri.lambda = lambda_planes(tri.v);
  tri.depth_error = depth_error(tri.v);
  triangles_.push_back(tri);
  coverage_.push_back(options_.coverage == CoverageRule::EdgeFunction ? edge_function_setup(tri)
                                                                      : scanline_setup(tri));
}

void Rasterizer::draw(std::span<const glm::vec4> clip_positions,
                      std::span<const std::uint32_t> indices, unsigned threads,
                      std::span<const glm::vec4> clip_errors) {
  add_triangles(clip_positions, indices, clip_errors);
  // The rows shared among the threads: blocks of kRowsPerShare, round robin.
  constexpr int kRowsPerShare = 16;
  fastpath::ThreadTeam team(threads);
  const unsigned shares = team.size();
  team.run(shares, [this, shares](unsigned share) {
    for (int y = static_cast<int>(share) * kRowsPerShare; y < options_.height;
         y += static_cast<int>(shares) * kRowsPerShare)
      cover_rows(y, std::min(y + kRowsPerShare, options_.height));
  });
}

void Rasterizer::cover_rows(int y_begin, int y_end) {
  y_begin = std::max(y_begin, 0);
  y_end = std::min(y_end, options_.height);
  const auto drawn = static_cast<std::uint32_t>(triangles_.size());
  std::uint32_t from = drawn;
  for (int y = y_begin; y < y_end; ++y) {
    auto& done = row_drawn_[static_cast<std::size_t>(y)];
    if (done == kStaleRow) {
      clear_row(static_cast<std::size_t>(y));
      done = 0;
    }
    from = std::min(from, done);
  }
  // Triangle by triangle in draw order, each over the block's rows: every pixel meets its
  // fragments in draw order, however the rows are grouped.
  for (std::uint32_t i = from; i < drawn; ++i) {
    const TriangleCoverage& c = coverage_[i];
    for (int y = std::max(y_begin, c.y_begin); y < std::min(y_end, c.y_end); ++y) {
      if (row_drawn_[static_cast<std::size_t>(y)] > i) continue;
      int first = 0, end = 0;
      if (options_.coverage == CoverageRule::EdgeFunction) {
        edge_function_run(c, y, first, end);
        if (first < end) span(i, y, first, end);
      } else {
        for (const auto& part : c.parts)
          if (scanline_run(part, y, first, end) && first < end) span(i, y, first, end);
      }
    }
  }
  for (int y = y_begin; y < y_end; ++y) row_drawn_[static_cast<std::size_t>(y)] = drawn;
}

bool Rasterizer::culled(bool counter_clockwise) const {
  switch (options_.cull_face) {
    case scene::CullFace::None:
      return false;
    case scene::CullFace::Back:
      return !counter_clockwise;  // GL_CCW is the front face
    case scene::CullFace::Front:
      return counter_clockwise;
  }
  return false;
}

void Rasterizer::span(std::uint32_t index, int y, int x_begin, int x_end) {
  auto& [first, last] =
      written_[static_cast<std::size_t>(y)];  // this thread's row: no other writes it
  first = std::min(first, x_begin);
  last = std::max(last, x_end);
  const RasterTriangle& tri = triangles_[index];
  DepthTest t;
  t.triangles = triangles_.data();
  t.self = static_cast<std::int32_t>(index);
  t.depth_error = tri.depth_error;
  t.tie_epsilon = options_.depth_tie_epsilon;
  t.plain_gap = std::max(options_.depth_tie_epsilon, tri.depth_error + largest_depth_error_);
  t.format = options_.depth_format;
  DepthPlane plane;
  plane.lambda = tri.lambda;
  for (std::size_t i = 0; i < 3; ++i) plane.vz[i] = static_cast<double>(tri.v[i].z);
  plane.y = y;
  const HitPlanes::At row =
      hits_.at(static_cast<std::size_t>(y) * static_cast<std::size_t>(options_.width));
  if (options_.batched_depth) {
    batched::depth_span(t, plane, row, x_begin, x_end, options_.width);
    return;
  }
  for (int x = x_begin; x < x_end; ++x)
    test_fragment(row, static_cast<std::size_t>(x), fragment_depth(plane, x, t.format), t);
}

std::vector<PixelHit> Rasterizer::all_hits() const {
  std::vector<PixelHit> out(hits_.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = hits_.get(i);
  return out;
}

void Rasterizer::set_winner(std::size_t pixel, std::int32_t triangle) {
  if (pixel >= hits_.size()) return;
  const auto width = static_cast<std::size_t>(options_.width);
  const auto x = static_cast<int>(pixel % width);
  const auto y = static_cast<int>(pixel / width);
  PixelHit h = hits_.get(pixel);
  h.triangle = triangle;
  h.depth = triangle >= 0 ? depth_at(triangle, x, y) : PixelHit{}.depth;
  hits_.at(pixel).set(0, h);
  auto& [first, last] = written_[static_cast<std::size_t>(y)];
  first = std::min(first, x);
  last = std::max(last, x + 1);
}

double Rasterizer::depth_at(std::int32_t triangle, int x, int y) const {
  const RasterTriangle& tri = triangles_[static_cast<std::size_t>(triangle)];
  DepthPlane plane;
  plane.lambda = tri.lambda;
  for (std::size_t i = 0; i < 3; ++i) plane.vz[i] = static_cast<double>(tri.v[i].z);
  plane.y = y;
  return fragment_depth(plane, x, options_.depth_format);
}

std::size_t Rasterizer::take_rivals(std::span<const std::size_t> pixels) {
  std::size_t taken = 0;
  for (const std::size_t at : pixels) {
    if (at >= hits_.size()) continue;
    PixelHit h = hits_.get(at);
    if (h.rival < 0) continue;
    std::swap(h.triangle, h.rival);
    std::swap(h.depth, h.rival_depth);
    hits_.at(at).set(0, h);
    ++taken;
  }
  return taken;
}

FragmentWeights Rasterizer::weights_at(const RasterTriangle& tri, double x, double y) {
  return detail::TriangleWeights(tri).at(x, y);
}

}  // namespace shadecheck::reference
