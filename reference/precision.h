// Precision models: the number types the reference evaluates the chapter's equations in.
//
// The same templated lighting code runs in
//   double  - PrecisionModel::Exact: the mathematical value the scene declares;
//   float   - PrecisionModel::Fp32: highp as llvmpipe and softpipe compute it;
//   Half    - PrecisionModel::Fp16: mediump as llvmpipe computes it on CPUs with F16C.
// Half is written here rather than taken from a library because its rounding is the point:
// every operation is carried out exactly (in double) and rounded once to binary16.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <compare>
#include <limits>
#include <string_view>

namespace shadecheck::reference {

enum class PrecisionModel { Exact, Fp32, Fp16 };

std::string_view to_string(PrecisionModel model);

// binary16 / mediump on llvmpipe: 10 explicit mantissa bits (11 significant), round to nearest
// even after every operation, largest finite 65504, values at or above 65520 overflow to
// infinity. Results below the smallest normal (2^-14) are flushed to zero, as Mesa flushes
// denormals in vertex and fragment work (FACTS); the tolerance allows either behaviour.
class Half {
 public:
  static constexpr int kMantissaBits = 10;
  static constexpr double kMaxFinite = 65504.0;
  static constexpr double kMinNormal = 0x1p-14;

  constexpr Half() = default;
  explicit Half(double x) : value_(round(x)) {}

  // Round an exact value to the nearest binary16 (ties to even), flushing subnormals. Works on
  // the double's bits: keep 10 of its 52 fraction bits, rounding the dropped 42 to nearest even
  // by adding just under half of the kept bit's weight, plus the kept bit itself (so a tie
  // carries only from an odd mantissa), then truncating; a carry into the exponent is the correct
  // result, and infinities stay infinite. No branch but NaN's: every operation of the fp16
  // model rounds, so this is the model's inner loop.
  static double round(double x) {
    if (std::isnan(x)) return x;
    constexpr int kDrop = 52 - kMantissaBits;
    constexpr std::uint64_t kMask = (std::uint64_t{1} << kDrop) - 1;
    constexpr std::uint64_t kHalfway = std::uint64_t{1} << (kDrop - 1);
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    const std::uint64_t odd = (bits >> kDrop) & 1U;
    double r = std::bit_cast<double>((bits + (kHalfway - 1) + odd) & ~kMask);
    const double a = std::fabs(r);
    r = a > kMaxFinite ? std::copysign(std::numeric_limits<double>::infinity(), x) : r;
    return a < kMinNormal ? std::copysign(0.0, x) : r;
  }

  explicit operator double() const { return value_; }
  double value() const { return value_; }

  friend Half operator+(Half a, Half b) { return Half(a.value_ + b.value_); }
  friend Half operator-(Half a, Half b) { return Half(a.value_ - b.value_); }
  friend Half operator*(Half a, Half b) { return Half(a.value_ * b.value_); }
  friend Half operator/(Half a, Half b) { return Half(a.value_ / b.value_); }
  friend Half operator-(Half a) { return from_bits(-a.value_); }
  friend bool operator==(Half a, Half b) { return a.value_ == b.value_; }
  friend auto operator<=>(Half a, Half b) { return a.value_ <=> b.value_; }

 private:
  static Half from_bits(double already_rounded) {
    Half h;
    h.value_ = already_rounded;
    return h;
  }
  double value_ = 0.0;
};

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
inline Half gl_max(Half a, Half b) { return a < b ? b : a; }
inline double gl_min(double a, double b) { return b < a ? b : a; }
inline float gl_min(float a, float b) { return b < a ? b : a; }
inline Half gl_min(Half a, Half b) { return b < a ? b : a; }
// GLSL's clamp(x, lo, hi) = min(max(x, lo), hi).
template <class T>
T gl_clamp(const T& x, const T& lo, const T& hi) {
  return gl_min(gl_max(x, lo), hi);
}
inline double gl_abs(double x) { return std::fabs(x); }
inline float gl_abs(float x) { return std::fabs(x); }
inline Half gl_abs(Half x) { return x < Half(0.0) ? -x : x; }
inline double inversesqrt(double x) { return 1.0 / std::sqrt(x); }
inline float inversesqrt(float x) { return 1.0f / std::sqrt(x); }
inline Half inversesqrt(Half x) { return Half(1.0 / std::sqrt(x.value())); }
// sqrt and pow, each correctly rounded in the model's format: the models' values of the terms
// beyond the chapter's. The bounds (bounded.h) allow what GLSL ES 3.00 allows the drivers.
inline double gl_sqrt(double x) { return std::sqrt(x); }
inline float gl_sqrt(float x) { return std::sqrt(x); }
inline Half gl_sqrt(Half x) { return Half(std::sqrt(x.value())); }
inline double gl_pow(double x, double y) { return std::pow(x, y); }
inline float gl_pow(float x, float y) { return std::pow(x, y); }
inline Half gl_pow(Half x, Half y) { return Half(std::pow(x.value(), y.value())); }

}  // namespace shadecheck::reference
