// The operations on batches (batch.h), included once per instruction set inside a namespace of
// the file that uses them; no include guard, no includes (the includer has batch.h's).
// NOLINTBEGIN(misc-definitions-in-headers)

SHADECHECK_BATCH_INLINE Batch load_batch(const double* from) {
  Batch b;
  std::memcpy(&b, from, sizeof b);
  return b;
}
SHADECHECK_BATCH_INLINE void store_batch(double* to, const Batch& b) { std::memcpy(to, &b, sizeof b); }
SHADECHECK_BATCH_INLINE Batch splat(double x) { return Batch{} + x; }
SHADECHECK_BATCH_INLINE Batch abs(const Batch& x) {
  return std::bit_cast<Batch>(std::bit_cast<BatchBits>(x) & std::numeric_limits<std::int64_t>::max());
}
// A mask's lanes (0 or -1) as one byte each, in one integer: GCC reduces a vector lane by lane.
SHADECHECK_BATCH_INLINE std::uint64_t mask_bytes(const BatchBits& m) {
  using Bytes = std::int8_t __attribute__((vector_size(8), aligned(1)));
  const Bytes b = __builtin_convertvector(m, Bytes);
  std::uint64_t r;
  std::memcpy(&r, &b, sizeof r);
  return r;
}
SHADECHECK_BATCH_INLINE bool any(const BatchBits& m) { return mask_bytes(m) != 0; }
SHADECHECK_BATCH_INLINE bool all(const BatchBits& m) { return mask_bytes(m) == ~std::uint64_t{0}; }
// Lanes set in a mask.
SHADECHECK_BATCH_INLINE std::size_t count(const BatchBits& m) {
  return static_cast<std::size_t>(std::popcount(mask_bytes(m))) / 8;
}
// std::isfinite lane by lane: the exponent is not all ones.
SHADECHECK_BATCH_INLINE BatchBits finite(const Batch& x) {
  constexpr std::int64_t kExponent = std::int64_t{0x7FF} << 52;
  return (std::bit_cast<BatchBits>(x) & kExponent) != kExponent;
}
// NaN tests and selections in integer operations: GCC turns x != x, and ?: on masks combined
// from several comparisons, into one branch per lane in a large function.
SHADECHECK_BATCH_INLINE BatchBits is_nan(const Batch& x) {
  return (std::bit_cast<BatchBits>(x) & std::numeric_limits<std::int64_t>::max()) > std::int64_t{0x7FF0000000000000};
}
SHADECHECK_BATCH_INLINE Batch select(const BatchBits& m, const Batch& yes, const Batch& no) {
  return std::bit_cast<Batch>((m & std::bit_cast<BatchBits>(yes)) | (~m & std::bit_cast<BatchBits>(no)));
}
// (m < x) ? x : m lane by lane, the running maximum's step: one instruction where the compiler
// makes a comparison and a blend (x86's max returns its second operand on NaN and on ties, which
// is m here).
SHADECHECK_BATCH_INLINE Batch keep_larger(const Batch& m, const Batch& x) {
#if SHADECHECK_BATCH_AVX512
  // (maskz: GCC 12's _mm512_max_pd reads an undefined vector, which -Wmaybe-uninitialized flags)
  return std::bit_cast<Batch>(_mm512_maskz_max_pd(0xFF, std::bit_cast<__m512d>(x), std::bit_cast<__m512d>(m)));
#else
  return m < x ? x : m;
#endif
}
SHADECHECK_BATCH_INLINE BatchFloat keep_larger(const BatchFloat& m, const BatchFloat& x) {
#if SHADECHECK_BATCH_AVX512
  return std::bit_cast<BatchFloat>(_mm256_max_ps(std::bit_cast<__m256>(x), std::bit_cast<__m256>(m)));
#else
  return m < x ? x : m;
#endif
}
// Lane i = first + i + 0.5: the pixel centres of a run (every sum is exact).
SHADECHECK_BATCH_INLINE Batch centres(int first) {
  return (static_cast<double>(first) + 0.5) + Batch{0, 1, 2, 3, 4, 5, 6, 7};
}
SHADECHECK_BATCH_INLINE BatchFloat to_floats(const Batch& b) { return __builtin_convertvector(b, BatchFloat); }
SHADECHECK_BATCH_INLINE Batch to_doubles(const BatchFloat& f) { return __builtin_convertvector(f, Batch); }

// Channel C of eight RGBA pixels (32 floats), as doubles: two loads and a shuffle, where lane
// by lane insertion would stall on store forwarding.
template <int C>
SHADECHECK_BATCH_INLINE Batch load_channel(const float* rgba) {
  Floats16 lo, hi;
  std::memcpy(&lo, rgba, sizeof lo);
  std::memcpy(&hi, rgba + 16, sizeof hi);
  const BatchFloat c = __builtin_shufflevector(lo, hi, C, 4 + C, 8 + C, 12 + C, 16 + C, 20 + C, 24 + C, 28 + C);
  return to_doubles(c);
}
// Eight four-channel double pixels (as glm::dvec4 lays them out) from four channels.
SHADECHECK_BATCH_INLINE void store_quads(double* out, const Batch* channel) {
  using Doubles16 = double __attribute__((vector_size(128), aligned(8)));
  const Doubles16 rg = __builtin_shufflevector(channel[0], channel[1], 0, 8, 1, 9, 2, 10, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15);
  const Doubles16 ba = __builtin_shufflevector(channel[2], channel[3], 0, 8, 1, 9, 2, 10, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15);
  const Batch q0 = __builtin_shufflevector(rg, ba, 0, 1, 16, 17, 2, 3, 18, 19);
  const Batch q1 = __builtin_shufflevector(rg, ba, 4, 5, 20, 21, 6, 7, 22, 23);
  const Batch q2 = __builtin_shufflevector(rg, ba, 8, 9, 24, 25, 10, 11, 26, 27);
  const Batch q3 = __builtin_shufflevector(rg, ba, 12, 13, 28, 29, 14, 15, 30, 31);
  store_batch(out, q0);
  store_batch(out + 8, q1);
  store_batch(out + 16, q2);
  store_batch(out + 24, q3);
}

// Half::round lane by lane (precision.h: the same bit operations, NaN kept).
SHADECHECK_BATCH_INLINE Batch round_half(const Batch& x) {
  constexpr int kDrop = 52 - 10;
  constexpr std::int64_t kMask = (std::int64_t{1} << kDrop) - 1;
  constexpr std::int64_t kHalfway = std::int64_t{1} << (kDrop - 1);
  const BatchBits bits = std::bit_cast<BatchBits>(x);
  const BatchBits odd = (bits >> kDrop) & 1;
  // Unsigned addition: a negative double's bits are a negative int64, and the carry must still
  // run into the exponent as Half::round's uint64 addition does (two's complement wraps alike).
  using U = std::uint64_t __attribute__((vector_size(64), aligned(8)));
  const U sum = std::bit_cast<U>(bits) + static_cast<std::uint64_t>(kHalfway - 1) + std::bit_cast<U>(odd);
  Batch r = std::bit_cast<Batch>(std::bit_cast<BatchBits>(sum) & ~kMask);
  const Batch a = abs(r);
  const Batch sign = std::bit_cast<Batch>(bits & std::numeric_limits<std::int64_t>::min());
  const Batch inf = std::bit_cast<Batch>(std::bit_cast<BatchBits>(splat(std::numeric_limits<double>::infinity())) |
                                         std::bit_cast<BatchBits>(sign));
  r = a > 65504.0 ? inf : r;
  r = a < 0x1p-14 ? sign : r;  // copysign(0, x)
  return select(is_nan(x), x, r);
}
// The same rounding of floats, each result a float (every binary16 is one). In the x86-64-v4
// copy F16C's conversion rounds: to nearest even, as Half::round, overflowing alike (at 65520),
// but to binary16's subnormals below 2^-14 where the model flushes. So the flush is a test of
// its own, on the float: below 2^-14 - 2^-26 it rounds (at 11 bits) below 2^-14; at or above,
// to 2^-14 or more, which F16C also gives. A NaN stays NaN (quiet).
SHADECHECK_BATCH_INLINE BatchFloat round_half(const BatchFloat& x) {
#if SHADECHECK_BATCH_AVX512
  const __m256 converted =
      _mm256_cvtph_ps(_mm256_cvtps_ph(std::bit_cast<__m256>(x), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC));
  const BatchInts bits = std::bit_cast<BatchInts>(x);
  const BatchFloat magnitude = std::bit_cast<BatchFloat>(bits & std::numeric_limits<std::int32_t>::max());
  const BatchFloat sign = std::bit_cast<BatchFloat>(bits & std::numeric_limits<std::int32_t>::min());
  return magnitude < 0x1.ffep-15F ? sign : std::bit_cast<BatchFloat>(converted);  // copysign(0, x)
#else
  return to_floats(round_half(to_doubles(x)));
#endif
}

// NOLINTEND(misc-definitions-in-headers)
