// How far Mesa's evaluation of one interpolated attribute may be from the exact plane through
// the triangle's vertex values: the arithmetic part of the interpolation bound (tolerance.h).
//
// llvmpipe and softpipe set up, per attribute and per triangle, a plane a0 + dadx x + dady y in
// fp32: the vertex values a_k = s_k / w_k (s_k times the vertex's 1/w), their differences from
// one vertex j (llvmpipe's first, softpipe's lowest), the cross products with the window
// coordinates' differences, times 1 / (twice the area); then a0 = a_j - (dadx x_j + dady y_j),
// anchored at the framebuffer origin. A fragment evaluates a0 + dadx x + dady y (llvmpipe at its
// block's corner, then the offsets within the block) and divides by the 1/w plane's value.
//
// A sliver triangle's area is tiny, so its planes' coefficients are large, and a bound that
// takes each term's magnitude alone (|lambda_i| |a_i|) grows without limit on it. But the
// computed plane passes through (x_j, y_j, a_j) up to a0's roundings whatever its gradients'
// errors, so at a fragment c those errors count only times its distance from vertex j, and an
// error common to both gradients (1 / area's) counts only times P(c) - a_j, which is
// sum_k lambda_k(c) (a_k - a_j): small where the values are close, however steep the plane.
// With u = 2^-24 and the box the fragments lie in (the triangle's, widened by two pixels for the
// coverage band's undecided pixels):
//   fixed      = (rx |c_x - x_j| + ry |c_y - y_j|) / |area| + u (|dadx| |c_x - x_j| + ...)
//                + u (|dadx| |x_j| + |dady| |y_j|) + 3 u M0 + 6 u (M0 + |dadx| |c_x| + |dady|
//                |c_y|)
//   per_weight = max_k e(a_k) + |dadx| d_x + |dady| d_y + s max_k |a_k - a_j|
// where rx, ry bound the cross products' roundings (5 u on their terms' magnitudes), M0 = |a_j| +
// |dadx| |x_j| + |dady| |y_j| the anchor's magnitudes (a0 rounds three times on them, the
// evaluation six: llvmpipe's block corner and offsets), d the window positions' errors and s
// the relative error of 1 / area (the area's rounding, then the reciprocal's 2.5 ULP); the bound
// at c is fixed + sum_k |lambda_k(c)| per_weight, the sum being 1 inside the triangle. Which
// vertex is j is the backend's choice, so each part is the largest over the three.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "reference/rasterizer.h"

namespace shadecheck::reference {

// The bound above for the attribute whose drawn vertex values are `values`, over the fragments
// of `tri`: its part that holds anywhere in the box, and its part per unit of sum_k |lambda_k(c)|
// (the fragment's screen-linear barycentrics, which shift the plane with the vertex values'
// errors, the window positions' moves within WindowVertex::error_x and error_y, and the common
// scale's error). The plane is that of s / w when `per_w` (the values times each vertex's 1/w),
// or of the values themselves (the 1/w plane, values = 1/w_k); each vertex value carries its
// own rounding and the relative error of the backend's 1/w (WindowVertex::error_inv_w).
// Infinite where the triangle's area is within its own rounding of zero.
struct PlaneError {
  double fixed = 0.0;
  double per_weight = 0.0;
};
PlaneError plane_evaluation_error(const RasterTriangle& tri, const std::array<double, 3>& values,
                                  bool per_w);

// The perspective-correct value v = P_a / P_q at a fragment, computed as the quotient of the two
// computed planes: |v' - v| <= (E_a + |v| E_q) / (|P_q| - E_q), then the division's 2.5 ULP of
// |v'|, where E = fixed + weight_sum per_weight of each plane (above). `abs_q` is |P_q| there
// (the fragment's interpolated 1/w) and `weight_sum` its sum_k |lambda_k|. T is double, or lanes
// of doubles (fastpath), which give each lane the scalar's bits; always inlined, so that lanes
// wider than the build's instruction set never pass through a call.
template <class T>
[[gnu::always_inline]] inline T perspective_interpolation_error(const T& value_magnitude,
                                                                const T& abs_q, const T& weight_sum,
                                                                const PlaneError& value_plane,
                                                                const PlaneError& w_plane,
                                                                double u) {
  const T value_error = value_plane.fixed + weight_sum * value_plane.per_weight;
  const T w_error = w_plane.fixed + weight_sum * w_plane.per_weight;
  const T denominator = abs_q - w_error;
  const T quotient = (value_error + value_magnitude * w_error) / denominator;
  const T error = quotient + 5.0 * u * (value_magnitude + quotient);
  const T infinite = T{} + std::numeric_limits<double>::infinity();
  return denominator > 0.0 ? error : infinite;
}

}  // namespace shadecheck::reference
