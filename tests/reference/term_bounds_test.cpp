// The bounds of the terms beyond the chapter's (bounded.h): pow, sqrt, clamp and the gate hold
// every value a stage may compute from operands within their errors, in fp32 and in fp16, and
// are infinite exactly where GLSL leaves the result undefined.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "reference/bounded.h"
#include "reference/lighting.h"

namespace shadecheck::reference {
namespace {

ArithmeticBounds fp32() {
  ArithmeticBounds a;
  a.unit_roundoff = 0x1p-24;
  a.absolute_floor = 0x1p-126;
  a.max_finite = 3.4028234663852886e38;
  return a;
}

ArithmeticBounds fp16() {
  ArithmeticBounds a;
  a.unit_roundoff = 0x1p-11;
  a.absolute_floor = 0x1p-14;
  a.max_finite = 65504.0;
  return a;
}

// One operand: an exact value and an error of `part` of it, in the stage `a`, with the stage's
// floor (a value below the smallest normal is flushed to zero where the stage reads it).
BoundedValue operand(double value, double part, const ArithmeticBounds& a) {
  return {value, std::fabs(value) * part + a.absolute_floor, &a};
}

// Each of `samples` perturbed operands, rounded to the format as a stage holds them, then the
// operation in the format (the model's correctly rounded one): within the bound of the exact.
template <class Round, class Op, class Bounded>
void expect_holds(const ArithmeticBounds& a, Round round, Op op, Bounded bounded,
                  const char* what) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> cosine(0.0, 1.0), exponent(0.5, 200.0);
  for (int i = 0; i < 2000; ++i) {
    const BoundedValue x = operand(cosine(random), 4.0 * a.unit_roundoff, a);
    const BoundedValue y = operand(exponent(random), 2.0 * a.unit_roundoff, a);
    const BoundedValue r = bounded(x, y);
    ASSERT_TRUE(std::isfinite(r.error())) << what << " at " << x.value() << ", " << y.value();
    for (int k = 0; k < 8; ++k) {
      const double xs = round(x.value() + unit(random) * x.error());
      const double ys = round(y.value() + unit(random) * y.error());
      const double computed = round(op(std::max(xs, 0.0), ys));
      ASSERT_LE(std::fabs(computed - r.value()), r.error())
          << what << "(" << xs << ", " << ys << ") = " << computed << ", exact " << r.value();
    }
  }
}

double to_float(double x) { return static_cast<float>(x); }
double to_half(double x) { return Half::round(x); }

TEST(TermBounds, PowHoldsEveryComputedValue) {
  const auto pow = [](double x, double y) { return std::pow(x, y); };
  const auto bounded = [](const BoundedValue& x, const BoundedValue& y) { return gl_pow(x, y); };
  const ArithmeticBounds a32 = fp32(), a16 = fp16();
  expect_holds(a32, to_float, pow, bounded, "pow in fp32");
  expect_holds(a16, to_half, pow, bounded, "pow in fp16");
}

TEST(TermBounds, SqrtHoldsEveryComputedValue) {
  const auto sqrt = [](double x, double) { return std::sqrt(x); };
  const auto bounded = [](const BoundedValue& x, const BoundedValue&) { return gl_sqrt(x); };
  const ArithmeticBounds a32 = fp32(), a16 = fp16();
  expect_holds(a32, to_float, sqrt, bounded, "sqrt in fp32");
  expect_holds(a16, to_half, sqrt, bounded, "sqrt in fp16");
}

TEST(TermBounds, PowIsUnboundedWhereGlslLeavesItUndefined) {
  const ArithmeticBounds a = fp32();
  // pow(0, 0): x's interval reaches 0 and y's reaches 0.
  EXPECT_TRUE(std::isinf(gl_pow(BoundedValue(0.0, 1e-9, &a), BoundedValue(0.0, 0.0, &a)).error()));
  // A negative base.
  EXPECT_TRUE(std::isinf(gl_pow(BoundedValue(-0.5, 0.0, &a), BoundedValue(2.0, 0.0, &a)).error()));
  // x may be 0 but y is well above it: pow is near 0 there, and bounded.
  const BoundedValue near_zero = gl_pow(BoundedValue(1e-3, 2e-3, &a), BoundedValue(8.0, 0.0, &a));
  EXPECT_TRUE(std::isfinite(near_zero.error()));
  EXPECT_LT(near_zero.error(), 1e-20);
  // A huge exponent of a cosine short of 1: the result and its bound are tiny (fp32's flush of
  // results below its smallest normal, 1.2e-38, is the largest part).
  const BoundedValue tiny = gl_pow(BoundedValue(0.99, 1e-7, &a), BoundedValue(1e4, 0.0, &a));
  EXPECT_LT(tiny.value() + tiny.error(), 1e-37);
}

TEST(TermBounds, ClampOfAValueFarOutsideIsExact) {
  const ArithmeticBounds a = fp32();
  const BoundedValue below =
      gl_clamp(BoundedValue(-10.0, 0.5, &a), BoundedValue(0.0), BoundedValue(1.0));
  EXPECT_EQ(below.value(), 0.0);
  EXPECT_EQ(below.error(), 0.0);
  // Within reach of the edge: the part of the error that stays inside the range.
  const BoundedValue edge =
      gl_clamp(BoundedValue(0.9, 0.25, &a), BoundedValue(0.0), BoundedValue(1.0));
  EXPECT_DOUBLE_EQ(edge.error(), 0.25);
  const BoundedValue past =
      gl_clamp(BoundedValue(1.1, 0.25, &a), BoundedValue(0.0), BoundedValue(1.0));
  EXPECT_EQ(past.value(), 1.0);
  EXPECT_NEAR(past.error(), 0.15, 1e-15);
}

TEST(TermBounds, GateAllowsBothBranchesOnlyWhereTheSignIsOpen) {
  const ArithmeticBounds a = fp32();
  const BoundedValue term(0.5, 1e-6, &a);
  EXPECT_EQ(where_positive(BoundedValue(0.2, 1e-3, &a), term).error(), 1e-6);
  const BoundedValue closed = where_positive(BoundedValue(-0.2, 1e-3, &a), term);
  EXPECT_EQ(closed.value(), 0.0);
  EXPECT_EQ(closed.error(), 0.0);
  const BoundedValue open = where_positive(BoundedValue(1e-4, 1e-3, &a), term);
  EXPECT_GE(open.value() + open.error(), 0.5);  // the term, taken
  EXPECT_LE(open.value() - open.error(), 0.0);  // and 0, not taken
}

}  // namespace
}  // namespace shadecheck::reference
