// TriangleWeights: a triangle's numbers that weight its fragments, gathered once, and the
// weights themselves (weigh), for one fragment (Rasterizer::weights_at, the plain path) or for
// a batch of them (the fast path's kernels), so that every path weights a fragment with the
// same operations in the same order and gets the same bits.
//
// One step is shortened where that changes no bit: for a triangle the clipper did not touch,
// vertex i's weights over the source triangle are the unit vector e_i, so
// source[k] = ((0 + p_0 e_0k) + p_1 e_1k) + p_2 e_2k adds p_k and two zeros to +0, which gives
// p_k itself, or +0 where p_k is a zero of either sign: p_k + 0.0. That holds while every p_i is
// finite (inf * 0 is NaN); otherwise the full sum runs.
#pragma once

#include <array>
#include <cmath>

#include "reference/rasterizer.h"
#include "reference/value_ops.h"

namespace shadecheck::reference::detail {

struct TriangleWeights {
  std::array<double, 3> a{}, b{}, c{}, q{};  // lambda_i(x, y) = a_i + b_i x + c_i y; q_i = 1/w_i
  std::array<std::array<double, 3>, 3> source{};  // vertex i's weights over the source triangle
  bool unit_source = false;

  TriangleWeights() = default;
  explicit TriangleWeights(const RasterTriangle& tri) { gather(tri); }

  void gather(const RasterTriangle& tri) {
    unit_source = true;
    for (std::size_t i = 0; i < 3; ++i) {
      a[i] = tri.lambda[i].x;
      b[i] = tri.lambda[i].y;
      c[i] = tri.lambda[i].z;
      q[i] = static_cast<double>(tri.v[i].inv_w);
      source[i] = tri.v[i].weights;
      for (std::size_t k = 0; k < 3; ++k)
        unit_source = unit_source && source[i][k] == (i == k ? 1.0 : 0.0);
    }
  }

  FragmentWeights at(double x, double y) const;
};

// The weights of the fragments at x (one centre, or a batch's lanes) on row centre y:
// screen-linear lambda_i, perspective-correct p_i = lambda_i q_i / sum_k lambda_k q_k, and the
// weights over the source triangle, sum_i p_i source_i.
template <class Ops, class Weights>
SHADECHECK_VALUE_INLINE void weigh(const TriangleWeights& t, const typename Ops::Value& x, double y,
                                   Weights& w) {
  using Value = typename Ops::Value;
  Value sum = Ops::splat(0.0);
  for (std::size_t i = 0; i < 3; ++i) {
    w.linear[i] = t.a[i] + t.b[i] * x + t.c[i] * y;
    w.perspective[i] = w.linear[i] * t.q[i];
    sum += w.perspective[i];
  }
  const Value inverse = Ops::splat(1.0) / sum;
  for (std::size_t i = 0; i < 3; ++i) w.perspective[i] *= inverse;
  const auto& p = w.perspective;
  decltype(Ops::finite(x)) all_finite{};
  if (t.unit_source) {
    all_finite = Ops::finite(p[0]) & Ops::finite(p[1]) & Ops::finite(p[2]);
    if (Ops::all(all_finite)) {
      for (std::size_t k = 0; k < 3; ++k) w.source[k] = p[k] + 0.0;
      return;
    }
  }
  for (std::size_t k = 0; k < 3; ++k) {
    w.source[k] = Ops::splat(0.0);
    for (std::size_t i = 0; i < 3; ++i) w.source[k] += p[i] * t.source[i][k];
  }
  if (t.unit_source)
    for (std::size_t k = 0; k < 3; ++k)
      w.source[k] = Ops::select(all_finite, p[k] + 0.0, w.source[k]);
}

inline FragmentWeights TriangleWeights::at(double x, double y) const {
  FragmentWeights w;
  weigh<ScalarOps>(*this, x, y, w);
  return w;
}

}  // namespace shadecheck::reference::detail
