#include "reference/clip.h"

#include <bit>
#include <cmath>

namespace shadecheck::reference {

namespace {

// draw_context.c's plane[0..5]; a vertex is inside a plane where dot4(clip, plane) >= 0.
constexpr float kPlanes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1},
                                 {0, 1, 0, 1},  {0, 0, 1, 1}, {0, 0, -1, 1}};

float distance(const glm::vec4& v, int plane) {
  const float* p = kPlanes[plane];
  return v[0] * p[0] + v[1] * p[1] + v[2] * p[2] + v[3] * p[3];  // dot4, summed left to right
}

// IS_NEGATIVE: the sign bit, so -0 counts as outside.
bool outside(float d) { return std::signbit(d); }

// interp(): out + t * (in - out), per component; the weights with the same t.
ClipVertex towards(const ClipVertex& out, const ClipVertex& in, float t) {
  ClipVertex v;
  for (int k = 0; k < 4; ++k) v.clip[k] = out.clip[k] + t * (in.clip[k] - out.clip[k]);
  for (std::size_t k = 0; k < 3; ++k)
    v.weights[k] = out.weights[k] + static_cast<double>(t) * (in.weights[k] - out.weights[k]);
  return v;
}

}  // namespace

unsigned outside_planes(const glm::vec4& clip) {
  unsigned mask = 0;
  for (int p = 0; p < 6; ++p)
    if (distance(clip, p) < 0.0F) mask |= 1U << p;
  return mask;
}

ClippedPolygon clip_to_view_volume(const std::array<ClipVertex, 3>& triangle) {
  ClippedPolygon poly;
  unsigned mask = 0;  // the vertex stage's clip mask, or-ed over the three vertices
  for (std::size_t i = 0; i < 3; ++i) {
    poly.v[i] = triangle[i];
    mask |= outside_planes(triangle[i].clip);
  }
  poly.count = 3;
  poly.clipped = mask != 0;
  std::array<ClipVertex, 9> out;
  while (mask != 0 && poly.count >= 3) {
    const int plane = std::countr_zero(mask);
    mask &= ~(1U << plane);
    const auto n = static_cast<std::size_t>(poly.count);
    std::size_t m = 0;
    const ClipVertex* prev = &poly.v[0];
    float d_prev = distance(prev->clip, plane);
    if (!std::isfinite(d_prev)) return {};
    for (std::size_t i = 1; i <= n; ++i) {
      const ClipVertex* v = &poly.v[i % n];
      const float d = distance(v->clip, plane);
      if (!std::isfinite(d)) return {};
      if (!outside(d_prev) && m < out.size()) out[m++] = *prev;
      if (outside(d) != outside(d_prev) && m < out.size()) {
        out[m++] = outside(d) ? towards(*v, *prev, d / (d - d_prev))
                              : towards(*prev, *v, d_prev / (d_prev - d));
      }
      prev = v;
      d_prev = d;
    }
    poly.v = out;
    poly.count = static_cast<int>(m);
  }
  if (poly.count < 3) poly.count = 0;
  return poly;
}

}  // namespace shadecheck::reference
