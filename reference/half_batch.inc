// The fp16 model's rounding (precision.h's Half::round) on batches, for the kernels that
// evaluate in that model: included in a kernel after fastpath/batch_ops.inc, whose operations
// it uses; no include guard, no includes.
// NOLINTBEGIN(misc-definitions-in-headers)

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
  const U sum =
      std::bit_cast<U>(bits) + static_cast<std::uint64_t>(kHalfway - 1) + std::bit_cast<U>(odd);
  Batch r = std::bit_cast<Batch>(std::bit_cast<BatchBits>(sum) & ~kMask);
  const Batch a = abs(r);
  const Batch sign = std::bit_cast<Batch>(bits & std::numeric_limits<std::int64_t>::min());
  const Batch inf = std::bit_cast<Batch>(
      std::bit_cast<BatchBits>(splat(std::numeric_limits<double>::infinity())) |
      std::bit_cast<BatchBits>(sign));
  r = a > 65504.0 ? inf : r;
  r = a < 0x1p-14 ? sign : r;  // copysign(0, x)
  return select(is_nan(x), x, r);
}
// The same rounding of floats, each result a float (every binary16 is one), through double.
SHADECHECK_BATCH_INLINE BatchFloat round_half(const BatchFloat& x) {
  return to_floats(round_half(to_doubles(x)));
}

// NOLINTEND(misc-definitions-in-headers)
