// The operations on batches (batch.h), included once per instruction set inside a namespace of
// the file that uses them; no include guard, no includes (the includer has batch.h's).
// NOLINTBEGIN(misc-definitions-in-headers)

// The kernels name the lane types as their own: each copy's namespace sees them unqualified.
using ::shadecheck::fastpath::Batch;
using ::shadecheck::fastpath::BatchBits;
using ::shadecheck::fastpath::BatchFloat;
using ::shadecheck::fastpath::BatchInts;
using ::shadecheck::fastpath::Floats16;
using ::shadecheck::fastpath::kBatch;

SHADECHECK_BATCH_INLINE Batch load_batch(const double* from) {
  Batch b;
  std::memcpy(&b, from, sizeof b);
  return b;
}
SHADECHECK_BATCH_INLINE void store_batch(double* to, const Batch& b) {
  std::memcpy(to, &b, sizeof b);
}
SHADECHECK_BATCH_INLINE Batch splat(double x) { return Batch{} + x; }
SHADECHECK_BATCH_INLINE Batch abs(const Batch& x) {
  return std::bit_cast<Batch>(std::bit_cast<BatchBits>(x) &
                              std::numeric_limits<std::int64_t>::max());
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
  return (std::bit_cast<BatchBits>(x) & std::numeric_limits<std::int64_t>::max()) >
         std::int64_t{0x7FF0000000000000};
}
SHADECHECK_BATCH_INLINE Batch select(const BatchBits& m, const Batch& yes, const Batch& no) {
  return std::bit_cast<Batch>((m & std::bit_cast<BatchBits>(yes)) |
                              (~m & std::bit_cast<BatchBits>(no)));
}
// (m < x) ? x : m lane by lane, the running maximum's step (NaN in x leaves m).
SHADECHECK_BATCH_INLINE Batch keep_larger(const Batch& m, const Batch& x) { return m < x ? x : m; }
SHADECHECK_BATCH_INLINE BatchFloat keep_larger(const BatchFloat& m, const BatchFloat& x) {
  return m < x ? x : m;
}
// Lane i = first + i + 0.5: the pixel centres of a run (every sum is exact).
SHADECHECK_BATCH_INLINE Batch centres(int first) {
  return (static_cast<double>(first) + 0.5) + Batch{0, 1, 2, 3, 4, 5, 6, 7};
}
SHADECHECK_BATCH_INLINE BatchFloat to_floats(const Batch& b) {
  return __builtin_convertvector(b, BatchFloat);
}
SHADECHECK_BATCH_INLINE Batch to_doubles(const BatchFloat& f) {
  return __builtin_convertvector(f, Batch);
}

// Channel C of eight RGBA pixels (32 floats), as doubles: two loads and a shuffle, where lane
// by lane insertion would stall on store forwarding.
template <int C>
SHADECHECK_BATCH_INLINE Batch load_channel(const float* rgba) {
  Floats16 lo, hi;
  std::memcpy(&lo, rgba, sizeof lo);
  std::memcpy(&hi, rgba + 16, sizeof hi);
  const BatchFloat c =
      __builtin_shufflevector(lo, hi, C, 4 + C, 8 + C, 12 + C, 16 + C, 20 + C, 24 + C, 28 + C);
  return to_doubles(c);
}
// Eight four-channel double pixels (as glm::dvec4 lays them out) from four channels.
SHADECHECK_BATCH_INLINE void store_quads(double* out, const Batch* channel) {
  using Doubles16 = double __attribute__((vector_size(128), aligned(8)));
  const Doubles16 rg = __builtin_shufflevector(channel[0], channel[1], 0, 8, 1, 9, 2, 10, 3, 11, 4,
                                               12, 5, 13, 6, 14, 7, 15);
  const Doubles16 ba = __builtin_shufflevector(channel[2], channel[3], 0, 8, 1, 9, 2, 10, 3, 11, 4,
                                               12, 5, 13, 6, 14, 7, 15);
  const Batch q0 = __builtin_shufflevector(rg, ba, 0, 1, 16, 17, 2, 3, 18, 19);
  const Batch q1 = __builtin_shufflevector(rg, ba, 4, 5, 20, 21, 6, 7, 22, 23);
  const Batch q2 = __builtin_shufflevector(rg, ba, 8, 9, 24, 25, 10, 11, 26, 27);
  const Batch q3 = __builtin_shufflevector(rg, ba, 12, 13, 28, 29, 14, 15, 30, 31);
  store_batch(out, q0);
  store_batch(out + 8, q1);
  store_batch(out + 16, q2);
  store_batch(out + 24, q3);
}

// NOLINTEND(misc-definitions-in-headers)
