// BoundedValue: a number type for first-order forward error analysis. It carries the exact
// value of a quantity and a bound on |computed - exact| for an implementation whose arithmetic
// obeys ArithmeticBounds. Running the lighting templates on it propagates per-operation error
// bounds through exactly the equations the other precision models evaluate.
//
// Rules (u = unit roundoff of the stage, f = absolute floor per operation, m(x) = |x| + e(x)):
//   x +- y : e = e(x) + e(y)                               + u m(result) + f   (0.5 ULP)
//   x * y  : e = |x| e(y) + |y| e(x) + e(x) e(y)           + u m(result) + f   (0.5 ULP)
//   x / y  : e = (|x| e(y) + |y| e(x)) / (|y| (|y| - e(y))) + 5 u m(result) + f (2.5 ULP)
//   inversesqrt(x): e = 1/sqrt(x - e(x)) - 1/sqrt(x)       + 4 u m(result) + f (2 ULP)
//   max(x, y): e = max(e(x), e(y))  (max is 1-Lipschitz and exact)
//   dot(x, y), n terms, any summation order (and with or without FMA):
//          e = sum(|x_i| e(y_i) + |y_i| e(x_i) + e(x_i) e(y_i)) + gamma_n sum(m(x_i) m(y_i)) +
//          (2n-1) f where gamma_n = n u / (1 - n u): n roundings each at most u times the sum of
//          |products|.
//   normalize(v) = v * inversesqrt(dot(v, v)): what those rules give, or, where v's error is a
//          sizeable part of |v|, per component the smaller of that and a bound on the
//          normalisation itself (see normalize below)
// One ULP of a result r is at most 2 u |r| for a normal r, hence the factors 2 * ulps.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "reference/value_ops.h"
#include "reference/vector.h"

namespace shadecheck::reference {

// How one stage's arithmetic rounds, as bounds (see tolerance.h for where the numbers come from).
struct ArithmeticBounds {
  double unit_roundoff = 0.0;   // u: relative error of one correctly rounded +, -, *
  double absolute_floor = 0.0;  // per operation: flushed denormals, or lowp's absolute precision
  double max_finite = std::numeric_limits<double>::infinity();  // beyond it: overflow
  double division_ulps = 2.5;
  double inversesqrt_ulps = 2.0;
};

// The exact value and the error bound of one quantity (ScalarOps), or of one per fragment in the
// batched kernels (value_ops.h): the rules above, written once for both.
template <class Ops>
class Bounded {
 public:
  using Value = typename Ops::Value;

  Bounded() = default;
  // An exact constant (a literal such as the 0.0 of max(dot, 0.0)).
  explicit Bounded(double exact) : value_(Ops::splat(exact)), error_(Ops::splat(0.0)) {}
  Bounded(const Value& exact, const Value& error, const ArithmeticBounds* arithmetic)
      : value_(exact), error_(error), arithmetic_(arithmetic) {}

  const Value& value() const { return value_; }
  const Value& error() const { return error_; }
  Value magnitude() const { return Ops::abs(value_) + error_; }
  const ArithmeticBounds* arithmetic() const { return arithmetic_; }
  explicit operator double() const { return value_; }

  // The arithmetic of an operation on x and y: one per program, unset on exact constants.
  static const ArithmeticBounds* pick(const Bounded& x, const Bounded& y) {
    return x.arithmetic_ != nullptr ? x.arithmetic_ : y.arithmetic_;
  }

  // The result of one rounding of `value` whose inputs already carry `propagated` error. The
  // overflow test is one unordered comparison: e is NaN wherever the value is (it adds a
  // multiple of |value|), and |value| + e, of two non-negative numbers, is NaN only then.
  SHADECHECK_VALUE_INLINE static Bounded rounded(const Value& value, const Value& propagated,
                                                 double ulps, const ArithmeticBounds* a) {
    if (a == nullptr) return {value, propagated, nullptr};
    const Value e = propagated + 2.0 * ulps * a->unit_roundoff * (Ops::abs(value) + propagated) +
                    a->absolute_floor;
    return {value, Ops::select(!(Ops::abs(value) + e <= a->max_finite), Ops::splat(kInfinity), e),
            a};
  }

  SHADECHECK_VALUE_INLINE friend Bounded operator+(const Bounded& x, const Bounded& y) {
    return rounded(x.value_ + y.value_, x.error_ + y.error_, 0.5, pick(x, y));
  }
  SHADECHECK_VALUE_INLINE friend Bounded operator-(const Bounded& x, const Bounded& y) {
    return rounded(x.value_ - y.value_, x.error_ + y.error_, 0.5, pick(x, y));
  }
  SHADECHECK_VALUE_INLINE friend Bounded operator-(const Bounded& x) {
    return {-x.value_, x.error_, x.arithmetic_};
  }
  SHADECHECK_VALUE_INLINE friend Bounded operator*(const Bounded& x, const Bounded& y) {
    const Value propagated =
        Ops::abs(x.value_) * y.error_ + Ops::abs(y.value_) * x.error_ + x.error_ * y.error_;
    return rounded(x.value_ * y.value_, propagated, 0.5, pick(x, y));
  }
  // max and min: exact, and 1-Lipschitz in each operand.
  SHADECHECK_VALUE_INLINE friend Bounded gl_max(const Bounded& x, const Bounded& y) {
    return {Ops::select(x.value_ < y.value_, y.value_, x.value_),
            Ops::select(x.error_ < y.error_, y.error_, x.error_), pick(x, y)};
  }
  SHADECHECK_VALUE_INLINE friend Bounded gl_min(const Bounded& x, const Bounded& y) {
    return {Ops::select(y.value_ < x.value_, y.value_, x.value_),
            Ops::select(x.error_ < y.error_, y.error_, x.error_), pick(x, y)};
  }
  SHADECHECK_VALUE_INLINE friend Bounded gl_abs(const Bounded& x) {
    return {Ops::abs(x.value_), x.error_, x.arithmetic_};
  }
  SHADECHECK_VALUE_INLINE friend Bounded inversesqrt(const Bounded& x) {
    const Value value = Ops::splat(1.0) / Ops::sqrt(x.value_);
    const Value low = x.value_ - x.error_;
    const Value propagated =
        Ops::select(low > 0.0, Ops::splat(1.0) / Ops::sqrt(low) - value, Ops::splat(kInfinity));
    return rounded(value, propagated, x.arithmetic_ ? x.arithmetic_->inversesqrt_ulps : 0.0,
                   x.arithmetic_);
  }

  // An n-term dot product under any summation order (see the header comment). The value is
  // summed left to right, vector.h's order, so that it is the exact evaluation's.
  template <std::size_t N>
  SHADECHECK_VALUE_INLINE static Bounded dot_any_order(const Bounded* const (&x)[N],
                                                       const Bounded* const (&y)[N]) {
    const ArithmeticBounds* a = nullptr;
    Value value = x[0]->value_ * y[0]->value_;
    Value propagated = Ops::splat(0.0), sum_abs = Ops::splat(0.0);
    for (std::size_t i = 0; i < N; ++i) {
      if (a == nullptr) a = pick(*x[i], *y[i]);
      if (i > 0) value = value + x[i]->value_ * y[i]->value_;
      propagated += Ops::abs(x[i]->value_) * y[i]->error_ + Ops::abs(y[i]->value_) * x[i]->error_ +
                    x[i]->error_ * y[i]->error_;
      sum_abs += x[i]->magnitude() * y[i]->magnitude();
    }
    if (a == nullptr) return {value, propagated, nullptr};
    const double nu = static_cast<double>(N) * a->unit_roundoff;
    const Value e =
        propagated + nu / (1.0 - nu) * sum_abs + static_cast<double>(2 * N - 1) * a->absolute_floor;
    // (sum_abs > max_finite || isnan(e)) as one unordered test: a NaN sum_abs makes e NaN, and a
    // NaN e comes from an infinite or NaN operand, which makes sum_abs infinite or NaN.
    return {value, Ops::select(!(sum_abs <= a->max_finite), Ops::splat(kInfinity), e), a};
  }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  Value value_{};
  Value error_{};
  const ArithmeticBounds* arithmetic_ = nullptr;
};

using BoundedValue = Bounded<ScalarOps>;

// Order-free overloads: preferred over vector.h's templates, which fix one order.
template <class Ops>
SHADECHECK_VALUE_INLINE Bounded<Ops> dot(const Vec3<Bounded<Ops>>& a, const Vec3<Bounded<Ops>>& b) {
  return Bounded<Ops>::dot_any_order({&a.x, &a.y, &a.z}, {&b.x, &b.y, &b.z});
}

template <class Ops>
Vec4<Bounded<Ops>> operator*(const Mat4<Bounded<Ops>>& m, const Vec4<Bounded<Ops>>& v) {
  const auto& c = m.columns;
  const Bounded<Ops>* const vv[4] = {&v.x, &v.y, &v.z, &v.w};
  using B = Bounded<Ops>;
  return {B::dot_any_order({&c[0].x, &c[1].x, &c[2].x, &c[3].x}, vv),
          B::dot_any_order({&c[0].y, &c[1].y, &c[2].y, &c[3].y}, vv),
          B::dot_any_order({&c[0].z, &c[1].z, &c[2].z, &c[3].z}, vv),
          B::dot_any_order({&c[0].w, &c[1].w, &c[2].w, &c[3].w}, vv)};
}

// x / y: the division's rule (scalar only: no batched kernel divides).
inline BoundedValue operator/(const BoundedValue& x, const BoundedValue& y) {
  const ArithmeticBounds* a = BoundedValue::pick(x, y);
  const double d = std::fabs(y.value());
  const double propagated =
      d > y.error() ? (std::fabs(x.value()) * y.error() + d * x.error()) / (d * (d - y.error()))
                    : std::numeric_limits<double>::infinity();
  return BoundedValue::rounded(x.value() / y.value(), propagated, a ? a->division_ulps : 0.0, a);
}

// sqrt(x): monotonic, so the interval of x's values maps to the interval of the results; then
// GLSL ES 3.00's sqrt, inherited from 1.0 / inversesqrt(x): inversesqrt's ULPs and division's.
inline BoundedValue gl_sqrt(const BoundedValue& x) {
  const double value = std::sqrt(x.value());
  const double low = x.value() - x.error();
  const double propagated = x.value() >= 0.0 ? std::max(std::sqrt(x.value() + x.error()) - value,
                                                        value - std::sqrt(low > 0.0 ? low : 0.0))
                                             : std::numeric_limits<double>::infinity();
  const ArithmeticBounds* a = x.arithmetic();
  return BoundedValue::rounded(value, propagated, a ? a->inversesqrt_ulps + a->division_ulps : 0.0,
                               a);
}

// pow(x, y) for x >= 0 (GLSL leaves x < 0, and x = 0 with y <= 0, undefined: no bound).
// Propagated: pow is monotonic in each argument for x > 0, so over the box of the operands'
// values its extremes lie at the corners. Rounding: GLSL ES 3.00 section 4.5.1 gives pow as
// exp2(y * log2(x)), log2 within 3 ULP (absolute 2^-21 in [0.5, 2], which is 8 u of fp32's
// u = 2^-24, and 8 u in any format), exp2 within (3 + 2 |t|) ULP of t = y log2 x. An error dt
// in t is a factor 2^dt on the result, so at |t| <= T the result is off by at most a part
//   G(T) = 2^dt (1 + (3 + 2 T) 2u) - 1,  dt = max(8 u |y|, 6 u T) + 2 u T,
// of an exact value no larger than the largest corner. Where T passes 64 with t < 0 (x < 1),
// a result with |t| > 64 is 2^-|t|, off by at most 2^-|t| G(|t|), which falls as |t| grows:
// at most 2^-s G(s) for s the larger of 64 and the box's least |t|.
inline BoundedValue gl_pow(const BoundedValue& x, const BoundedValue& y) {
  const ArithmeticBounds* a = BoundedValue::pick(x, y);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double value = std::pow(x.value(), y.value());
  const double x_low = std::max(x.value() - x.error(), 0.0), x_high = x.value() + x.error();
  const double y_low = y.value() - y.error(), y_high = y.value() + y.error();
  if (!(x.value() >= 0.0) || (x_low <= 0.0 && y_low <= 0.0) || std::isnan(value))
    return {value, kInf, a};
  double low = kInf, high = 0.0, t_max = 0.0, t_min = kInf;
  bool positive_t = false;
  for (const double cx : {x_low, x_high}) {
    for (const double cy : {y_low, y_high}) {
      const double corner = std::pow(cx, cy);
      const double t = cy * std::log2(cx);
      low = std::min(low, corner);
      high = std::max(high, corner);
      t_max = std::max(t_max, std::fabs(t));
      t_min = std::min(t_min, std::fabs(t));
      positive_t = positive_t || t > 0.0;
    }
  }
  if (x_low <= 1.0 && x_high >= 1.0) t_min = 0.0;  // |t| is 0 at x = 1, inside the box
  const double propagated = std::max(high - value, value - low);
  if (a == nullptr) return {value, propagated, nullptr};
  const double u = a->unit_roundoff, y_max = std::max(std::fabs(y_low), std::fabs(y_high));
  const auto part = [&](double t) {
    const double dt = std::max(8.0 * u * y_max, 6.0 * u * t) + 2.0 * u * t;
    return std::exp2(dt) * (1.0 + (3.0 + 2.0 * t) * 2.0 * u) - 1.0;
  };
  double rounding = high * part(t_max);
  if (t_max > 64.0 && !positive_t) {
    const double far = std::max(64.0, t_min);
    rounding = (t_min <= 64.0 ? high * part(64.0) : 0.0) + std::exp2(-far) * part(far);
  }
  return BoundedValue::rounded(value, propagated + rounding, 0.0, a);
}

// clamp(x, lo, hi) under error bounds, for exact lo and hi: clamp is monotonic, so x's interval
// maps to the interval between its ends' clamps. min(max()) with their rules would keep all of
// x's error where x is far outside the range and the result is lo or hi whatever the error.
inline BoundedValue gl_clamp(const BoundedValue& x, const BoundedValue& lo,
                             const BoundedValue& hi) {
  if (lo.error() > 0.0 || hi.error() > 0.0 || std::isnan(x.value()))
    return gl_min(gl_max(x, lo), hi);
  const auto clamp = [&](double v) { return std::min(std::max(v, lo.value()), hi.value()); };
  const double value = clamp(x.value());
  const double low = clamp(x.value() - x.error()), high = clamp(x.value() + x.error());
  return {value, std::max(value - low, high - value), x.arithmetic()};
}

// where_positive (lighting.h) under error bounds: where the test's error leaves its sign open,
// either branch may be taken, so the bound reaches the other one (0, exactly) too.
inline BoundedValue where_positive(const BoundedValue& test, const BoundedValue& value) {
  const double t = test.value();
  if (t - test.error() > 0.0) return value;
  if (t + test.error() <= 0.0 && !std::isnan(t)) return BoundedValue(0.0, 0.0, value.arithmetic());
  if (std::isnan(t)) return {0.0, std::numeric_limits<double>::infinity(), value.arithmetic()};
  if (t > 0.0)
    return {value.value(), std::max(value.error(), std::fabs(value.value())), value.arithmetic()};
  return {0.0, value.magnitude(), value.arithmetic()};
}

// Where normalize's first bound on 1/|v| is at most this part of it, it is kept as it is.
inline constexpr double kLinearised = 0x1p-4;

// GLSL normalize(v) = v * inversesqrt(dot(v, v)) under error bounds. The first bound is the rules
// above, operation by operation. They linearise: they treat v and inversesqrt(dot(v, v)) as
// independent, so once v's error is a sizeable part of |v| (the interpolation term of a sliver
// triangle reaches ~0.5 on a unit normal) the interval they give dot(v, v) reaches zero and the
// bound is infinite, though no vector within v's errors is near zero and the result is a unit
// vector whatever the input. So where their bound on 1/|v| is more than kLinearised of it, each
// component's bound is the smaller of theirs and a second, on the normalisation itself. Below
// that the first is kept: to first order it is at most twice the second (e_i and sum n_j e_j
// are each at most E, below), and the second would cost the per-fragment pass two square roots
// and a division per normalize in every lane.
// The second: every v' with |v'_i - v_i| <= e_i has |v' - v| <= E = |(e_i)| and |v'| >= L =
// |(max(|v_i| - e_i, 0))|, and for nonzero vectors
//   |v'/|v'| - v/|v||^2 = (|v' - v|^2 - (|v'| - |v|)^2) / (|v'| |v|) <= E^2 / (L |v|),
// so each component of v'/|v'| is within d = min(E / sqrt(L |v|), 1 + |n_i|) of n_i = v_i/|v|.
// The stage's three roundings of normalize(v') add, with u, f, ulps the stage's:
//   dot: |v'|^2 (1 + rho), |rho| <= rho1 = gamma_3 + 5 f / L^2, which must be at most 1/2;
//   inversesqrt: (1 + sigma) / |v'| + phi, |phi| <= f, |sigma| <= sigma1 =
//     (1 + 2 ulps u) (1 + rho1/2 + rho1^2) - 1, as (1 + rho)^-1/2 - 1 lies within
//     rho1/2 + rho1^2 of 0 for |rho| <= rho1 <= 1/2;
//   the product: relative u and f, so component i is off by at most
//     |n'_i| (sigma1 + u + sigma1 u) + (|v_i| + e_i) f (1 + u) + f, |n'_i| <= min(1, |n_i| + d).
// The second is finite exactly where zero is outside v's errors (L > 0), the dot's rounding stays
// short of flushing it to zero (rho1 <= 1/2) and nothing overflows: elsewhere normalize may
// return NaN, and the bound stays the first one's, infinite. It reuses 1/|v| and |n_i| from the
// first bound's values.
template <class Ops>
SHADECHECK_VALUE_INLINE Vec3<Bounded<Ops>> normalize(const Vec3<Bounded<Ops>>& v) {
  using B = Bounded<Ops>;
  using Value = typename Ops::Value;
  const B scale = inversesqrt(dot(v, v));
  const Vec3<B> first = v * scale;
  const ArithmeticBounds* a = v.x.arithmetic() != nullptr   ? v.x.arithmetic()
                              : v.y.arithmetic() != nullptr ? v.y.arithmetic()
                                                            : v.z.arithmetic();
  // Exact constants, or a first bound good enough to keep (in every lane: a batch with no
  // coarse lane, nearly every one, costs no more).
  if (a == nullptr) return first;
  const auto coarse = !(scale.error() <= kLinearised * scale.value());
  if (!Ops::any(coarse)) return first;
  const B* in[3] = {&v.x, &v.y, &v.z};
  const B* fo[3] = {&first.x, &first.y, &first.z};
  Value e2 = Ops::splat(0.0), l2 = Ops::splat(0.0), m2 = Ops::splat(0.0);
  for (const B* c : in) {
    const Value x = Ops::abs(c->value()), e = c->error();
    const Value low = Ops::select(x - e > 0.0, x - e, Ops::splat(0.0));
    e2 += e * e;
    l2 += low * low;
    m2 += (x + e) * (x + e);
  }
  const double u = a->unit_roundoff, f = a->absolute_floor, k = 2.0 * a->inversesqrt_ulps * u;
  const Value inverse_least = Ops::splat(1.0) / Ops::sqrt(l2);
  const Value rho = 3.0 * u / (1.0 - 3.0 * u) + 5.0 * f * (inverse_least * inverse_least);
  const Value sigma = k + (1.0 + k) * (0.5 * rho + rho * rho);
  const Value turn = Ops::sqrt(e2 * scale.value() * inverse_least);
  const auto bounded = (l2 > 0.0) & (rho <= 0.5) & (m2 <= a->max_finite) &
                       ((1.0 + sigma) * inverse_least + f <= a->max_finite);
  Vec3<B> out;
  B* to[3] = {&out.x, &out.y, &out.z};
  for (std::size_t i = 0; i < 3; ++i) {
    const Value x = Ops::abs(in[i]->value()), e = in[i]->error();
    const Value n = Ops::abs(fo[i]->value());  // |v_i| / |v|
    const Value d = Ops::select(turn < 1.0 + n, turn, 1.0 + n);
    const Value unit = Ops::select(n + d < 1.0, n + d, Ops::splat(1.0));
    Value g = d + unit * (sigma + u + sigma * u) + (x + e) * f * (1.0 + u) + f;
    g = Ops::select(bounded & coarse, g, Ops::splat(std::numeric_limits<double>::infinity()));
    // A NaN g (from a NaN or zero v) fails the test and keeps the first bound.
    *to[i] = B(fo[i]->value(), Ops::select(g < fo[i]->error(), g, fo[i]->error()), a);
  }
  return out;
}

// vector.h's robust_normalize under error bounds. Its branch (m <= 0) is where first-order
// analysis would be unsound, so it is bounded apart: an exact zero stays zero when nothing can
// perturb it; a largest component that its error could take to zero leaves the result zero or
// a unit vector of any direction, within 1 (or, from a unit vector, 2) of the exact one per
// component.
inline Vec3<BoundedValue> robust_normalize(const Vec3<BoundedValue>& v) {
  const BoundedValue m = gl_max(gl_abs(v.x), gl_max(gl_abs(v.y), gl_abs(v.z)));
  const ArithmeticBounds* a = m.arithmetic();
  if (std::isnan(m.value())) {
    const BoundedValue nan(m.value(), std::numeric_limits<double>::infinity(), a);
    return {nan, nan, nan};
  }
  if (m.value() <= 0.0) {
    const BoundedValue zero(0.0, m.error() > 0.0 ? 1.0 : 0.0, a);
    return {zero, zero, zero};
  }
  if (m.value() <= m.error()) {
    const double length = std::sqrt(v.x.value() * v.x.value() + v.y.value() * v.y.value() +
                                    v.z.value() * v.z.value());
    return {BoundedValue(v.x.value() / length, 2.0, a), BoundedValue(v.y.value() / length, 2.0, a),
            BoundedValue(v.z.value() / length, 2.0, a)};
  }
  const Vec3<BoundedValue> s{v.x / m, v.y / m, v.z / m};
  return s * inversesqrt(dot(s, s));
}

}  // namespace shadecheck::reference
