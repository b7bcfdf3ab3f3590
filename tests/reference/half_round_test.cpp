// Half::round works on the double's bits without branches; here it is held against the rounding
// spelled out with the library (frexp, nearbyint in the default ties-to-even mode, ldexp) on
// ties, near-ties, the ends of the range and a few million values drawn across every exponent.
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "reference/precision.h"

namespace shadecheck::reference {
namespace {

// binary16 with subnormals flushed, as precision.h states it: 11 significant bits at x's own
// exponent, ties to even, then the range.
double spec_round(double x) {
  if (!std::isfinite(x) || x == 0.0) return x;
  int e = 0;
  const double m = std::frexp(x, &e);  // x = m 2^e, 0.5 <= |m| < 1
  const double r = std::ldexp(std::nearbyint(std::ldexp(m, 11)), e - 11);
  if (std::fabs(r) > Half::kMaxFinite) return std::copysign(std::numeric_limits<double>::infinity(), x);
  if (std::fabs(r) < Half::kMinNormal) return std::copysign(0.0, x);
  return r;
}

void expect_same(double x) {
  const double got = Half::round(x), want = spec_round(x);
  if (std::isnan(want)) {
    EXPECT_TRUE(std::isnan(got)) << x;
    return;
  }
  EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want)) << std::hexfloat << x;
}

TEST(HalfRound, AgreesWithTheSpecOnEdges) {
  ASSERT_EQ(std::fegetround(), FE_TONEAREST);
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {0.0, -0.0, inf, -inf, std::numeric_limits<double>::quiet_NaN(), 1.0, 0x1p-14, 0x1p-15,
                   0x1p-14 - 0x1p-26, 0x1p-14 - 0x1p-25, 65504.0, 65519.0, 65519.99, 65520.0, 1e300, 1e-300,
                   std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()})
    for (double s : {1.0, -1.0}) expect_same(s * x);
  // Every tie and its neighbours in a few binades: k + 1/2 ULP, odd and even k.
  for (int e : {-14, -3, 0, 7, 15})
    for (int k = 1024; k < 2048; ++k) {
      const double tie = std::ldexp(k + 0.5, e - 10);
      for (double x : {tie, std::nextafter(tie, 0.0), std::nextafter(tie, inf)}) {
        expect_same(x);
        expect_same(-x);
      }
    }
}

TEST(HalfRound, AgreesWithTheSpecOnRandomValues) {
  std::mt19937_64 gen(20261213);
  std::uniform_real_distribution<double> mantissa(0.5, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 20);
  std::uniform_int_distribution<std::uint64_t> any_bits;
  for (int i = 0; i < 2'000'000; ++i) {
    expect_same(std::ldexp(mantissa(gen), exponent(gen)) * (i % 2 ? 1.0 : -1.0));
    if (i % 8 == 0) expect_same(std::bit_cast<double>(any_bits(gen)));
  }
}

}  // namespace
}  // namespace shadecheck::reference
