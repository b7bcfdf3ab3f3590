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
#include <limits>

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

class BoundedValue {
 public:
  BoundedValue() = default;
  // An exact constant (a literal such as the 0.0 of max(dot, 0.0)).
  explicit BoundedValue(double exact) : value_(exact) {}
  BoundedValue(double exact, double error, const ArithmeticBounds* arithmetic)
      : value_(exact), error_(error), arithmetic_(arithmetic) {}

  double value() const { return value_; }
  double error() const { return error_; }
  double magnitude() const { return std::fabs(value_) + error_; }
  const ArithmeticBounds* arithmetic() const { return arithmetic_; }
  explicit operator double() const { return value_; }

  // The result of one rounding of `value` whose inputs already carry `propagated` error.
  static BoundedValue rounded(double value, double propagated, double ulps,
                              const ArithmeticBounds* a) {
    if (a == nullptr) return {value, propagated, nullptr};
    double e = propagated + 2.0 * ulps * a->unit_roundoff * (std::fabs(value) + propagated) +
               a->absolute_floor;
    if (std::fabs(value) + e > a->max_finite || std::isnan(e))
      e = std::numeric_limits<double>::infinity();
    return {value, e, a};
  }

  // A value entering a stage (a uniform uploaded, a varying read): one rounding with its own
  // unit roundoff and floor, after which `a` governs the arithmetic.
  static BoundedValue converted(const BoundedValue& x, double unit_roundoff, double floor,
                                const ArithmeticBounds* a) {
    double e = x.error_ + unit_roundoff * x.magnitude() + floor;
    if (a != nullptr && x.magnitude() > a->max_finite) e = std::numeric_limits<double>::infinity();
    return {x.value_, e, a};
  }

  friend BoundedValue operator+(const BoundedValue& x, const BoundedValue& y) {
    return rounded(x.value_ + y.value_, x.error_ + y.error_, 0.5, pick(x, y));
  }
  friend BoundedValue operator-(const BoundedValue& x, const BoundedValue& y) {
    return rounded(x.value_ - y.value_, x.error_ + y.error_, 0.5, pick(x, y));
  }
  friend BoundedValue operator-(const BoundedValue& x) {
    return {-x.value_, x.error_, x.arithmetic_};
  }
  friend BoundedValue operator*(const BoundedValue& x, const BoundedValue& y) {
    const double propagated =
        std::fabs(x.value_) * y.error_ + std::fabs(y.value_) * x.error_ + x.error_ * y.error_;
    return rounded(x.value_ * y.value_, propagated, 0.5, pick(x, y));
  }
  friend BoundedValue operator/(const BoundedValue& x, const BoundedValue& y) {
    const ArithmeticBounds* a = pick(x, y);
    const double d = std::fabs(y.value_);
    const double propagated =
        d > y.error_ ? (std::fabs(x.value_) * y.error_ + d * x.error_) / (d * (d - y.error_))
                     : std::numeric_limits<double>::infinity();
    return rounded(x.value_ / y.value_, propagated, a ? a->division_ulps : 0.0, a);
  }
  friend BoundedValue gl_max(const BoundedValue& x, const BoundedValue& y) {
    return {x.value_ < y.value_ ? y.value_ : x.value_, std::max(x.error_, y.error_), pick(x, y)};
  }
  friend BoundedValue gl_min(const BoundedValue& x, const BoundedValue& y) {
    return {y.value_ < x.value_ ? y.value_ : x.value_, std::max(x.error_, y.error_), pick(x, y)};
  }
  friend BoundedValue inversesqrt(const BoundedValue& x) {
    const double value = 1.0 / std::sqrt(x.value_);
    const double low = x.value_ - x.error_;
    const double propagated =
        low > 0.0 ? 1.0 / std::sqrt(low) - value : std::numeric_limits<double>::infinity();
    return rounded(value, propagated, x.arithmetic_ ? x.arithmetic_->inversesqrt_ulps : 0.0,
                   x.arithmetic_);
  }

  // sqrt(x): monotonic, so the interval of x's values maps to the interval of the results; then
  // GLSL ES 3.00's sqrt, inherited from 1.0 / inversesqrt(x): inversesqrt's ULPs and division's.
  friend BoundedValue gl_sqrt(const BoundedValue& x) {
    const double value = std::sqrt(x.value_);
    const double low = x.value_ - x.error_;
    const double propagated = x.value_ >= 0.0 ? std::max(std::sqrt(x.value_ + x.error_) - value,
                                                         value - std::sqrt(low > 0.0 ? low : 0.0))
                                              : std::numeric_limits<double>::infinity();
    const ArithmeticBounds* a = x.arithmetic_;
    return rounded(value, propagated, a ? a->inversesqrt_ulps + a->division_ulps : 0.0, a);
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
  friend BoundedValue gl_pow(const BoundedValue& x, const BoundedValue& y) {
    const ArithmeticBounds* a = pick(x, y);
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double value = std::pow(x.value_, y.value_);
    const double x_low = std::max(x.value_ - x.error_, 0.0), x_high = x.value_ + x.error_;
    const double y_low = y.value_ - y.error_, y_high = y.value_ + y.error_;
    if (!(x.value_ >= 0.0) || (x_low <= 0.0 && y_low <= 0.0) || std::isnan(value))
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
    return rounded(value, propagated + rounding, 0.0, a);
  }

  // n-term dot product under any summation order (see the header comment).
  template <int N>
  static BoundedValue dot_any_order(const BoundedValue (&x)[N], const BoundedValue (&y)[N]) {
    const ArithmeticBounds* a = nullptr;
    double value = 0.0, propagated = 0.0, sum_abs = 0.0;
    for (int i = 0; i < N; ++i) {
      if (a == nullptr) a = pick(x[i], y[i]);
      value += x[i].value_ * y[i].value_;
      propagated += std::fabs(x[i].value_) * y[i].error_ + std::fabs(y[i].value_) * x[i].error_ +
                    x[i].error_ * y[i].error_;
      sum_abs += x[i].magnitude() * y[i].magnitude();
    }
    if (a == nullptr) return {value, propagated, nullptr};
    const double nu = N * a->unit_roundoff;
    double e = propagated + nu / (1.0 - nu) * sum_abs + (2 * N - 1) * a->absolute_floor;
    if (sum_abs > a->max_finite || std::isnan(e)) e = std::numeric_limits<double>::infinity();
    return {value, e, a};
  }

 private:
  static const ArithmeticBounds* pick(const BoundedValue& x, const BoundedValue& y) {
    return x.arithmetic_ != nullptr ? x.arithmetic_ : y.arithmetic_;
  }
  double value_ = 0.0;
  double error_ = 0.0;
  const ArithmeticBounds* arithmetic_ = nullptr;
};

// Order-free overloads: preferred over vector.h's templates, which fix one order.
inline BoundedValue dot(const Vec3<BoundedValue>& a, const Vec3<BoundedValue>& b) {
  const BoundedValue x[3] = {a.x, a.y, a.z};
  const BoundedValue y[3] = {b.x, b.y, b.z};
  return BoundedValue::dot_any_order(x, y);
}

inline Vec4<BoundedValue> operator*(const Mat4<BoundedValue>& m, const Vec4<BoundedValue>& v) {
  const BoundedValue vv[4] = {v.x, v.y, v.z, v.w};
  auto row = [&](auto pick) {
    const BoundedValue r[4] = {pick(m.columns[0]), pick(m.columns[1]), pick(m.columns[2]),
                               pick(m.columns[3])};
    return BoundedValue::dot_any_order(r, vv);
  };
  return {row([](const Vec4<BoundedValue>& c) { return c.x; }),
          row([](const Vec4<BoundedValue>& c) { return c.y; }),
          row([](const Vec4<BoundedValue>& c) { return c.z; }),
          row([](const Vec4<BoundedValue>& c) { return c.w; })};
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

inline BoundedValue gl_abs(const BoundedValue& x) {
  return {std::fabs(x.value()), x.error(), x.arithmetic()};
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
// return NaN, and the bound stays the first one's, infinite. per_fragment_batch.inc repeats this
// operation for operation, reusing 1/|v| and |n_i| from the first bound's values, as here.
inline Vec3<BoundedValue> normalize(const Vec3<BoundedValue>& v) {
  const BoundedValue scale = inversesqrt(dot(v, v));
  const Vec3<BoundedValue> first = v * scale;
  const ArithmeticBounds* a = v.x.arithmetic() != nullptr   ? v.x.arithmetic()
                              : v.y.arithmetic() != nullptr ? v.y.arithmetic()
                                                            : v.z.arithmetic();
  // Exact constants, or a first bound good enough to keep.
  if (a == nullptr || scale.error() <= kLinearised * scale.value()) return first;
  const BoundedValue* in[3] = {&v.x, &v.y, &v.z};
  const BoundedValue* fo[3] = {&first.x, &first.y, &first.z};
  double e2 = 0.0, l2 = 0.0, m2 = 0.0;
  for (const BoundedValue* c : in) {
    const double x = std::fabs(c->value()), e = c->error();
    const double low = x - e > 0.0 ? x - e : 0.0;
    e2 += e * e;
    l2 += low * low;
    m2 += (x + e) * (x + e);
  }
  const double u = a->unit_roundoff, f = a->absolute_floor, k = 2.0 * a->inversesqrt_ulps * u;
  const double inverse_least = 1.0 / std::sqrt(l2);
  const double rho = 3.0 * u / (1.0 - 3.0 * u) + 5.0 * f * (inverse_least * inverse_least);
  const double sigma = k + (1.0 + k) * (0.5 * rho + rho * rho);
  const double turn = std::sqrt(e2 * scale.value() * inverse_least);
  const bool bounded = l2 > 0.0 && rho <= 0.5 && m2 <= a->max_finite &&
                       (1.0 + sigma) * inverse_least + f <= a->max_finite;
  BoundedValue out[3];
  for (std::size_t i = 0; i < 3; ++i) {
    const double x = std::fabs(in[i]->value()), e = in[i]->error();
    const double n = std::fabs(fo[i]->value());  // |v_i| / |v|
    const double d = turn < 1.0 + n ? turn : 1.0 + n;
    const double unit = n + d < 1.0 ? n + d : 1.0;
    double g = d + unit * (sigma + u + sigma * u) + (x + e) * f * (1.0 + u) + f;
    g = bounded ? g : std::numeric_limits<double>::infinity();
    // A NaN g (from a NaN or zero v) fails the test and keeps the first bound.
    out[i] = BoundedValue(fo[i]->value(), g < fo[i]->error() ? g : fo[i]->error(), a);
  }
  return {out[0], out[1], out[2]};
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
