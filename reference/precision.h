// Precision models: the number types the reference evaluates the chapter's equations in.
//
// The same templated lighting code runs in
//   double  - PrecisionModel::Exact: the mathematical value the scene declares;
//   float   - PrecisionModel::Fp32: highp as llvmpipe and softpipe compute it;
//   Half    - PrecisionModel::Fp16: mediump as llvmpipe computes it on CPUs with F16C.
// Half is written here rather than taken from a library because its rounding is the point:
// every operation is carried out exactly (in double) and rounded once to binary16. Its rules
// are templates (value_ops.h), which the batched kernels run on eight fragments at once.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <compare>
#include <limits>
#include <string_view>

#include "reference/value_ops.h"

namespace shadecheck::reference {

enum class PrecisionModel { Exact, Fp32, Fp16 };

std::string_view to_string(PrecisionModel model);

// binary16 / mediump on llvmpipe: 10 explicit mantissa bits (11 significant), round to nearest
// even after every operation, largest finite 65504, values at or above 65520 overflow to
// infinity. Results below the smallest normal (2^-14) are flushed to zero, as Mesa flushes
// denormals in vertex and fragment work (FACTS); the tolerance allows either behaviour.
inline constexpr int kBinary16MantissaBits = 10;
inline constexpr double kBinary16MaxFinite = 65504.0;
inline constexpr double kBinary16MinNormal = 0x1p-14;

// Round exact values (doubles: one, or a batch's lanes, value_ops.h) to the nearest binary16
// (ties to even), flushing subnormals. Works on the double's bits: keep 10 of its 52 fraction
// bits, rounding the dropped 42 to nearest even by adding just under half of the kept bit's
// weight, plus the kept bit itself (so a tie carries only from an odd mantissa), then
// truncating; a carry into the exponent is the correct result, and infinities stay infinite.
// No branch: every operation of the fp16 model rounds, so this is the model's inner loop.
template <class Ops>
SHADECHECK_VALUE_INLINE typename Ops::Value round_to_binary16(const typename Ops::Value& x) {
  using Bits = typename Ops::Bits;
  constexpr int kDrop = 52 - kBinary16MantissaBits;
  constexpr std::uint64_t kMask = (std::uint64_t{1} << kDrop) - 1;
  constexpr std::uint64_t kHalfway = std::uint64_t{1} << (kDrop - 1);
  constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
  const Bits bits = Ops::bits(x);
  const Bits odd = (bits >> kDrop) & std::uint64_t{1};
  auto r = Ops::from_bits((bits + (kHalfway - 1) + odd) & ~kMask);
  const auto a = Ops::abs(r);
  const Bits sign = bits & kSign;
  const auto infinity =
      Ops::from_bits(Ops::bits(Ops::splat(std::numeric_limits<double>::infinity())) | sign);
  r = Ops::select(a > kBinary16MaxFinite, infinity, r);
  r = Ops::select(a < kBinary16MinNormal, Ops::from_bits(sign), r);  // copysign(0, x)
  return Ops::select(Ops::is_nan(x), x, r);
}

// The fp16 model's number type. Each operation is carried out on Ops::Value and rounded once
// with Ops::nearest. Half carries doubles, so every operation is exact before its rounding; the
// batched kernels carry floats (per_fragment_batch.inc says why that rounds alike).
template <class Ops>
class Binary16 {
 public:
  using Value = typename Ops::Value;
  static constexpr int kMantissaBits = kBinary16MantissaBits;
  static constexpr double kMaxFinite = kBinary16MaxFinite;
  static constexpr double kMinNormal = kBinary16MinNormal;

  constexpr Binary16() = default;
  // A constant (a literal, a uniform, an attribute) rounded to binary16.
  explicit Binary16(double x) : value_(Ops::splat(round(x))) {}
  static double round(double x) { return round_to_binary16<ScalarOps>(x); }
  // An operation's result, rounded.
  SHADECHECK_VALUE_INLINE static Binary16 nearest(const Value& exact) {
    return from_rounded(Ops::nearest(exact));
  }

  explicit operator double() const { return value_; }
  const Value& value() const { return value_; }

  SHADECHECK_VALUE_INLINE friend Binary16 operator+(const Binary16& a, const Binary16& b) {
    return nearest(a.value_ + b.value_);
  }
  SHADECHECK_VALUE_INLINE friend Binary16 operator-(const Binary16& a, const Binary16& b) {
    return nearest(a.value_ - b.value_);
  }
  SHADECHECK_VALUE_INLINE friend Binary16 operator*(const Binary16& a, const Binary16& b) {
    return nearest(a.value_ * b.value_);
  }
  friend Binary16 operator/(const Binary16& a, const Binary16& b) {
    return nearest(a.value_ / b.value_);
  }
  friend Binary16 operator-(const Binary16& a) { return from_rounded(-a.value_); }
  friend bool operator==(const Binary16& a, const Binary16& b) { return a.value_ == b.value_; }
  friend auto operator<=>(const Binary16& a, const Binary16& b) { return a.value_ <=> b.value_; }

  // max, min and abs are exact; inversesqrt is 1/sqrt as llvmpipe computes it (FACTS: no rsqrt
  // approximation) and sqrt is correctly rounded, each rounded once.
  SHADECHECK_VALUE_INLINE friend Binary16 gl_max(const Binary16& a, const Binary16& b) {
    return from_rounded(Ops::select(a.value_ < b.value_, b.value_, a.value_));
  }
  friend Binary16 gl_min(const Binary16& a, const Binary16& b) {
    return from_rounded(Ops::select(b.value_ < a.value_, b.value_, a.value_));
  }
  friend Binary16 gl_abs(const Binary16& a) {
    return from_rounded(Ops::select(a.value_ < 0.0, -a.value_, a.value_));
  }
  SHADECHECK_VALUE_INLINE friend Binary16 inversesqrt(const Binary16& x) {
    return nearest(Ops::splat(1.0) / Ops::sqrt(x.value_));
  }
  friend Binary16 gl_sqrt(const Binary16& x) { return nearest(Ops::sqrt(x.value_)); }

 private:
  SHADECHECK_VALUE_INLINE static Binary16 from_rounded(const Value& already_rounded) {
    Binary16 h;
    h.value_ = already_rounded;
    return h;
  }
  Value value_{};
};

// The fp16 model on one double at a time.
struct HalfOps : ScalarOps {
  static double nearest(double x) { return round_to_binary16<ScalarOps>(x); }
};
using Half = Binary16<HalfOps>;

// Conversions into a model's number type: a literal, a uniform or an attribute entering a stage.
template <class T>
T to(double x) {
  return T(x);
}
template <>
inline float to<float>(double x) {
  return static_cast<float>(x);
}
template <class T>
double as_double(T x) {
  return static_cast<double>(x);
}

// GLSL built-ins on scalars. max is exact in every model; inversesqrt is 1/sqrt as llvmpipe
// computes it (FACTS: no rsqrt approximation), rounded once in the model's format.
inline double gl_max(double a, double b) { return a < b ? b : a; }
inline float gl_max(float a, float b) { return a < b ? b : a; }
inline double gl_min(double a, double b) { return b < a ? b : a; }
inline float gl_min(float a, float b) { return b < a ? b : a; }
// GLSL's clamp(x, lo, hi) = min(max(x, lo), hi).
template <class T>
T gl_clamp(const T& x, const T& lo, const T& hi) {
  return gl_min(gl_max(x, lo), hi);
}
inline double gl_abs(double x) { return std::fabs(x); }
inline float gl_abs(float x) { return std::fabs(x); }
inline double inversesqrt(double x) { return 1.0 / std::sqrt(x); }
inline float inversesqrt(float x) { return 1.0f / std::sqrt(x); }
// sqrt and pow, each correctly rounded in the model's format: the models' values of the terms
// beyond the chapter's. The bounds (bounded.h) allow what GLSL ES 3.00 allows the drivers.
inline double gl_sqrt(double x) { return std::sqrt(x); }
inline float gl_sqrt(float x) { return std::sqrt(x); }
inline double gl_pow(double x, double y) { return std::pow(x, y); }
inline float gl_pow(float x, float y) { return std::pow(x, y); }
inline Half gl_pow(Half x, Half y) { return Half(std::pow(x.value(), y.value())); }

}  // namespace shadecheck::reference
