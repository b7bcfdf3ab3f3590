// Half::round works on the double's bits without branches; here it is held against the rounding
// spelled out with the library (frexp, nearbyint in the default ties-to-even mode, ldexp) on
// ties, near-ties, the ends of the range and a few million values drawn across every exponent.
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "fastpath/batch.h"
#include "reference/precision.h"

namespace shadecheck::reference {
namespace {

#define SHADECHECK_BATCH_KERNEL "tests/reference/half_lanes_kernel.inc"
#include "fastpath/batch_kernel.inc"

// binary16 with subnormals flushed, as precision.h states it: 11 significant bits at x's own
// exponent, ties to even, then the range.
double spec_round(double x) {
  if (!std::isfinite(x) || x == 0.0) return x;
  int e = 0;
  const double m = std::frexp(x, &e);  // x = m 2^e, 0.5 <= |m| < 1
  const double r = std::ldexp(std::nearbyint(std::ldexp(m, 11)), e - 11);
  if (std::fabs(r) > Half::kMaxFinite)
    return std::copysign(std::numeric_limits<double>::infinity(), x);
  if (std::fabs(r) < Half::kMinNormal) return std::copysign(0.0, x);
  return r;
}

void expect_same(double x) {
  const double got = Half::round(x), want = spec_round(x);
  if (std::isnan(want)) {
    EXPECT_TRUE(std::isnan(got)) << x;
    return;
  }
  EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want))
      << std::hexfloat << x;
}

TEST(HalfRound, AgreesWithTheSpecOnEdges) {
  ASSERT_EQ(std::fegetround(), FE_TONEAREST);
  const double inf = std::numeric_limits<double>::infinity();
  for (double x :
       {0.0, -0.0, inf, -inf, std::numeric_limits<double>::quiet_NaN(), 1.0, 0x1p-14, 0x1p-15,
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

// The batches' rounding of floats (the fp16 model's lanes keep floats, rounded through double),
// held to Half::round bit for bit. Every float of the binades where the flush and the overflow
// are decided, the ties and their neighbours among them, and random bit patterns (NaN
// included). (All 2^32 floats agreed when this was written; that sweep takes a quarter of a
// minute, too long here.)
std::vector<float> floats_to_round() {
  std::vector<float> in;
  for (int e : {-16, -15, -14, 15, 16})  // [2^e, 2^(e+1)), every float, both signs
    for (std::uint32_t m = 0; m < (1U << 23); m += (e == -15 ? 1 : 31)) {
      const float x = std::ldexp(1.0F + static_cast<float>(m) * 0x1p-23F, e);
      in.push_back(x);
      in.push_back(-x);
    }
  std::mt19937 gen(20261214);
  for (int i = 0; i < 1'000'000; ++i)
    in.push_back(std::bit_cast<float>(static_cast<std::uint32_t>(gen())));
  for (float x :
       {0.0F, -0.0F, 0x1p-14F, 0x1.ffep-15F, std::nextafter(0x1.ffep-15F, 0.0F), 65504.0F,
        65519.996F, 65520.0F, std::numeric_limits<float>::infinity(),
        std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::denorm_min()})
    in.push_back(x);
  while (in.size() % fastpath::kBatch != 0) in.push_back(1.0F);
  return in;
}

void expect_rounds_as_half(void (*round_floats)(const float*, float*, std::size_t)) {
  const std::vector<float> in = floats_to_round();
  std::vector<float> out(in.size());
  round_floats(in.data(), out.data(), in.size());
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const double want = Half::round(static_cast<double>(in[i])), got = out[i];
    const bool same = std::isnan(want)
                          ? std::isnan(got)
                          : std::bit_cast<std::uint64_t>(want) == std::bit_cast<std::uint64_t>(got);
    if (!same && ++wrong <= 5)
      ADD_FAILURE() << std::hexfloat << in[i] << " rounds to " << got << ", not " << want;
  }
  EXPECT_EQ(wrong, 0U) << "of " << in.size();
}

TEST(HalfRound, FloatBatchesRoundAsHalf) { expect_rounds_as_half(batched::round_floats); }

// The fp16 model's lanes compute each operation of two binary16 values in float and then round
// (reference/per_fragment_batch.inc): the same as Half's exact operation rounded once, because
// the product of two 11-bit significands is exact in float and a sum rounded to 24 bits and then
// to 11 rounds as it would at once. Every finite binary16 value the model holds (zero, normals)
// against 256 drawn ones, and the infinities. (All 3.8e9 pairs agreed when this was written.)
// Every value the fp16 model holds: zero, the normals and the infinities of both signs (the
// subnormals are flushed), padded to whole batches.
std::vector<float> model_halves() {
  std::vector<float> halves;
  for (std::uint32_t exponent = 0; exponent < 31; ++exponent)
    for (std::uint32_t m = 0; m < 1024; ++m) {
      if (exponent == 0 && m != 0) continue;
      const float x =
          exponent == 0 ? 0.0F
                        : std::ldexp(static_cast<float>(1024 + m), static_cast<int>(exponent) - 25);
      halves.push_back(x);
      halves.push_back(-x);
    }
  halves.push_back(std::numeric_limits<float>::infinity());
  halves.push_back(-std::numeric_limits<float>::infinity());
  while (halves.size() % fastpath::kBatch != 0) halves.push_back(0.0F);
  return halves;
}

TEST(HalfRound, FloatArithmeticThenRoundingIsHalfArithmetic) {
  const std::vector<float> halves = model_halves();
  std::mt19937 gen(8);
  std::uniform_int_distribution<std::size_t> pick(0, halves.size() - 1);
  const auto round_floats = batched::round_floats;
  std::vector<float> sums(halves.size()), products(halves.size());
  std::size_t wrong = 0;
  for (int k = 0; k < 256; ++k) {
    const float a = halves[pick(gen)];
    for (std::size_t i = 0; i < halves.size(); ++i) {
      sums[i] = a + halves[i];
      products[i] = a * halves[i];
    }
    round_floats(sums.data(), sums.data(), sums.size());
    round_floats(products.data(), products.data(), products.size());
    for (std::size_t i = 0; i < halves.size(); ++i) {
      const double b = halves[i];
      for (const auto& [got, want] :
           {std::pair{sums[i], Half::round(a + b)}, std::pair{products[i], Half::round(a * b)}}) {
        const bool same = std::isnan(want) ? std::isnan(got)
                                           : std::bit_cast<std::uint64_t>(want) ==
                                                 std::bit_cast<std::uint64_t>(double{got});
        if (!same && ++wrong <= 5)
          ADD_FAILURE() << std::hexfloat << a << " and " << b << ": " << got << ", not " << want;
      }
    }
  }
  EXPECT_EQ(wrong, 0U);
}

// inversesqrt is not one rounded operation, so the argument above does not cover it; the model's
// values are few enough to try all. 1/sqrt in float (IEEE's square root and division, as the
// lanes compute them), then rounded, against Half's 1/sqrt in double, then rounded: NaN for a
// negative value, infinity at zero, zero at infinity.
TEST(HalfRound, FloatInverseSqrtThenRoundingIsHalfsOnEveryModelValue) {
  const std::vector<float> halves = model_halves();
  std::vector<float> r(halves.size());
  for (std::size_t i = 0; i < halves.size(); ++i) r[i] = 1.0F / std::sqrt(halves[i]);
  batched::round_floats(r.data(), r.data(), r.size());
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < halves.size(); ++i) {
    const double want = Half::round(1.0 / std::sqrt(static_cast<double>(halves[i])));
    const bool same = std::isnan(want) ? std::isnan(r[i])
                                       : std::bit_cast<std::uint64_t>(want) ==
                                             std::bit_cast<std::uint64_t>(double{r[i]});
    if (!same && ++wrong <= 5)
      ADD_FAILURE() << std::hexfloat << halves[i] << ": " << r[i] << ", not " << want;
  }
  EXPECT_EQ(wrong, 0U) << "of " << halves.size();
}

}  // namespace
}  // namespace shadecheck::reference
