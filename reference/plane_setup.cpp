#include "reference/plane_setup.h"

#include <algorithm>

namespace shadecheck::reference {
namespace {

constexpr double kU =
    0x1p-24;  // fp32 unit roundoff: Mesa sets planes up and evaluates them in fp32
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The fragments a plane is evaluated at lie within the triangle's bounding box, widened by this
// much (pixels) for the coverage band's undecided pixels.
constexpr double kReach = 2.0;

}  // namespace

PlaneError plane_evaluation_error(const RasterTriangle& tri, const std::array<double, 3>& values,
                                  bool per_w) {
  std::array<double, 3> x{}, y{}, a{}, e{};
  double x_low = kInfinity, x_high = -kInfinity, y_low = kInfinity, y_high = -kInfinity;
  double moved_x = 0.0, moved_y = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const WindowVertex& v = tri.v[k];
    x[k] = v.x;
    y[k] = v.y;
    const double inverse_w_error = v.error_inv_w;
    // a_k: the value times the backend's 1/w, rounded; or the backend's 1/w itself.
    a[k] = per_w ? values[k] * static_cast<double>(v.inv_w) : values[k];
    e[k] = (per_w ? kU + inverse_w_error * (1.0 + kU) : inverse_w_error) * std::fabs(a[k]);
    x_low = std::min(x_low, x[k] - kReach);
    x_high = std::max(x_high, x[k] + kReach);
    y_low = std::min(y_low, y[k] - kReach);
    y_high = std::max(y_high, y[k] + kReach);
    moved_x = std::max(moved_x, static_cast<double>(v.error_x));
    moved_y = std::max(moved_y, static_cast<double>(v.error_y));
  }
  const double x_far = std::max(std::fabs(x_low), std::fabs(x_high));
  const double y_far = std::max(std::fabs(y_low), std::fabs(y_high));
  const double input_error = std::max({e[0], e[1], e[2]});
  PlaneError worst;
  for (std::size_t j = 0; j < 3; ++j) {
    const std::size_t m = (j + 1) % 3, b = (j + 2) % 3;
    // Twice the signed area from the differences from vertex j: each difference, each product
    // and the subtraction rounded once.
    const double dxm = x[m] - x[j], dym = y[m] - y[j], dxb = x[b] - x[j], dyb = y[b] - y[j];
    const double area = dxm * dyb - dxb * dym;
    const double area_error =
        3.0 * kU * (std::fabs(dxm * dyb) + std::fabs(dxb * dym)) + kU * std::fabs(area);
    if (!(std::fabs(area) > area_error)) return {kInfinity, kInfinity};
    // 1 / area is off by a factor within 1 +- scale_error (the area's error, then the
    // reciprocal's 2.5 ULP), common to both gradients.
    const double scale_error = area_error / (std::fabs(area) - area_error) + 5.0 * kU;
    // The value differences (magnitudes of the backend's inputs) and the cross products with
    // the coordinate differences: the differences', the factors' and products' roundings and
    // the subtraction's.
    const double da_m = std::fabs(a[m] - a[j]) + e[m] + e[j];
    const double da_b = std::fabs(a[b] - a[j]) + e[b] + e[j];
    const double nx = std::fabs(dyb) * da_m + std::fabs(dym) * da_b;  // |dyb da_m - da_b dym|
    const double ny = std::fabs(dxm) * da_b + std::fabs(dxb) * da_m;  // at most these sums
    const double nx_rounding = 5.0 * kU * nx, ny_rounding = 5.0 * kU * ny;
    const double inverse_area = (1.0 + scale_error) / std::fabs(area);
    // The computed gradients' magnitudes, dadx = nx * (1 / area) rounded.
    const double gx =
        (std::fabs(dyb * (a[m] - a[j]) - (a[b] - a[j]) * dym) + std::fabs(dyb) * (e[m] + e[j]) +
         std::fabs(dym) * (e[b] + e[j]) + nx_rounding) *
        inverse_area * (1.0 + kU);
    const double gy =
        (std::fabs(dxm * (a[b] - a[j]) - (a[m] - a[j]) * dxb) + std::fabs(dxm) * (e[b] + e[j]) +
         std::fabs(dxb) * (e[m] + e[j]) + ny_rounding) *
        inverse_area * (1.0 + kU);
    const double reach_x = std::max(std::fabs(x_low - x[j]), std::fabs(x_high - x[j]));
    const double reach_y = std::max(std::fabs(y_low - y[j]), std::fabs(y_high - y[j]));
    const double xj = std::fabs(x[j]) + 0.5, yj = std::fabs(y[j]) + 0.5;  // with a pixel offset
    const double m0 = std::fabs(a[j]) + e[j] + gx * xj + gy * yj;
    // The numerators' roundings count times the fragment's distance from vertex j, and so do the
    // gradients' own roundings; the anchor a0 rounds three times on magnitudes up to m0, the
    // evaluation six times, and each rounded anchor coordinate moves the plane by its gradient.
    const double fixed = (nx_rounding * reach_x + ny_rounding * reach_y) * inverse_area +
                         kU * (gx * reach_x + gy * reach_y) + kU * (gx * xj + gy * yj) +
                         3.0 * kU * m0 + 6.0 * kU * (m0 + gx * (x_far + 0.5) + gy * (y_far + 0.5));
    // Per unit of sum_k |lambda_k(c)|: the inputs' errors and the vertices' moves, which tilt
    // the plane through them, and the common scale's error times P(c) - a_j, which is
    // sum_k lambda_k(c) (a_k - a_j).
    const double spread = std::max(da_m, da_b);
    const double per_weight = input_error + gx * moved_x + gy * moved_y + scale_error * spread;
    worst.fixed = std::max(worst.fixed, fixed);
    worst.per_weight = std::max(worst.per_weight, per_weight);
  }
  // First-order bounds: a part in 2^20 more covers the products of errors left out above.
  constexpr double kSecondOrder = 1.0 + 0x1p-20;
  if (!std::isfinite(worst.fixed) || !std::isfinite(worst.per_weight))
    return {kInfinity, kInfinity};
  return {worst.fixed * kSecondOrder, worst.per_weight * kSecondOrder};
}

}  // namespace shadecheck::reference
