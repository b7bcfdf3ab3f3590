// TriangleWeights: Rasterizer::weights_at with the triangle's numbers gathered once, for
// FrameReference's rows, which weight every fragment of a triangle in a run of pixels.
//
// The arithmetic is weights_at's, operation for operation and in the same order, so the weights
// are the same bits (tests/check/compare_pass_test.cpp holds the pass to evaluate(), which calls
// weights_at). One step is shortened where that changes no bit: for a triangle the clipper did
// not touch, vertex i's weights over the source triangle are the unit vector e_i, so
// source[k] = ((0 + p_0 e_0k) + p_1 e_1k) + p_2 e_2k adds p_k and two zeros to +0, which gives
// p_k itself, or +0 where p_k is a zero of either sign: p_k + 0.0. That holds while every p_i is
// finite (inf * 0 is NaN); otherwise the full sum runs.
#pragma once

#include <array>
#include <cmath>

#include "reference/rasterizer.h"

namespace shadecheck::reference::detail {

struct TriangleWeights {
  std::array<double, 3> a{}, b{}, c{}, q{};  // lambda_i(x, y) = a_i + b_i x + c_i y; q_i = 1/w_i
  std::array<std::array<double, 3>, 3> source{};  // vertex i's weights over the source triangle
  bool unit_source = false;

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

  FragmentWeights at(double x, double y) const {
    FragmentWeights w;
    double sum = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      w.linear[i] = a[i] + b[i] * x + c[i] * y;
      w.perspective[i] = w.linear[i] * q[i];
      sum += w.perspective[i];
    }
    const double inverse = 1.0 / sum;
    for (std::size_t i = 0; i < 3; ++i) w.perspective[i] *= inverse;
    const auto& p = w.perspective;
    if (unit_source && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) {
      for (std::size_t k = 0; k < 3; ++k) w.source[k] = p[k] + 0.0;
      return w;
    }
    for (std::size_t k = 0; k < 3; ++k) {
      w.source[k] = 0.0;
      for (std::size_t i = 0; i < 3; ++i) w.source[k] += p[i] * source[i][k];
    }
    return w;
  }
};

}  // namespace shadecheck::reference::detail
