#include "extremes/viewport_clip.h"

#include <bit>
#include <cmath>

namespace shadecheck::extremes {

namespace {

// draw_context.c's plane[0..5]; a vertex is inside a plane where dot4(clip, plane) >= 0.
constexpr float kPlanes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0, 0, -1, 1}};

float distance(const glm::vec4& v, int plane) {
  const float* p = kPlanes[plane];
  return v[0] * p[0] + v[1] * p[1] + v[2] * p[2] + v[3] * p[3];  // dot4, summed left to right
}

// IS_NEGATIVE: the sign bit, so -0 counts as outside.
bool outside(float d) { return std::signbit(d); }

// interp(): out + t * (in - out), per component.
glm::vec4 towards(const glm::vec4& out, const glm::vec4& in, float t) {
  glm::vec4 v;
  for (int k = 0; k < 4; ++k) v[k] = out[k] + t * (in[k] - out[k]);
  return v;
}

}  // namespace

std::vector<glm::vec4> viewport_clip(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c) {
  std::vector<glm::vec4> poly{a, b, c};
  unsigned mask = 0;
  for (const auto& v : poly)
    for (int p = 0; p < 6; ++p)
      if (distance(v, p) < 0.0F) mask |= 1U << p;
  while (mask != 0 && poly.size() >= 3) {
    const int plane = std::countr_zero(mask);
    mask &= ~(1U << plane);
    std::vector<glm::vec4> out;
    const std::size_t n = poly.size();
    glm::vec4 prev = poly[0];
    float d_prev = distance(prev, plane);
    if (!std::isfinite(d_prev)) return {};  // draw discards a NaN
    for (std::size_t i = 1; i <= n; ++i) {
      const glm::vec4 v = poly[i % n];
      const float d = distance(v, plane);
      if (!std::isfinite(d)) return {};
      if (!outside(d_prev)) out.push_back(prev);
      if (outside(d) != outside(d_prev)) {
        out.push_back(outside(d) ? towards(v, prev, d / (d - d_prev)) : towards(prev, v, d_prev / (d_prev - d)));
      }
      prev = v;
      d_prev = d;
    }
    poly = std::move(out);
  }
  return poly;
}

std::vector<unsigned char> viewport_clipped_coverage(std::span<const glm::vec4> clip_positions,
                                                     std::span<const std::uint32_t> indices,
                                                     const reference::RasterizerOptions& raster) {
  reference::Rasterizer rasterizer(raster);
  std::vector<glm::vec4> pieces;
  std::vector<std::uint32_t> order;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    if (indices[t] >= clip_positions.size() || indices[t + 1] >= clip_positions.size() ||
        indices[t + 2] >= clip_positions.size())
      continue;
    const auto poly = viewport_clip(clip_positions[indices[t]], clip_positions[indices[t + 1]], clip_positions[indices[t + 2]]);
    // emit_poly's fan (v[i-1], v[i], v[0]): the provoking vertex last, as GL's default asks.
    for (std::size_t i = 2; i < poly.size(); ++i) {
      for (const glm::vec4& v : {poly[i - 1], poly[i], poly[0]}) {
        order.push_back(static_cast<std::uint32_t>(pieces.size()));
        pieces.push_back(v);
      }
    }
  }
  rasterizer.draw(pieces, order);
  std::vector<unsigned char> covered(rasterizer.hits().size(), 0);
  for (std::size_t i = 0; i < covered.size(); ++i) covered[i] = rasterizer.hits()[i].triangle >= 0 ? 1 : 0;
  return covered;
}

}  // namespace shadecheck::extremes
