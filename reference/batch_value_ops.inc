// value_ops.h's operations on batches (BatchOps), so that bounded.h's and precision.h's
// templates run on eight fragments at once: included in a kernel after fastpath/batch_ops.inc,
// whose operations it uses; no include guard, no includes.
// NOLINTBEGIN(misc-definitions-in-headers)

// The instruction set's square root, lane by lane: IEEE's correctly rounded one, as std::sqrt
// (sqrtsd) gives it, NaN for a negative lane as glibc's does. Written with intrinsics: GCC keeps
// std::sqrt per lane for errno (a branch and a scalar sqrt each, 9% of a per-fragment pass).
SHADECHECK_BATCH_INLINE Batch sqrt_lanes(const Batch& x) {
  Batch r;
  double lanes[kBatch];
  std::memcpy(lanes, &x, sizeof lanes);
  for (int i = 0; i < kBatch; i += 2)
    _mm_storeu_pd(lanes + i, _mm_sqrt_pd(_mm_loadu_pd(lanes + i)));
  std::memcpy(&r, lanes, sizeof r);
  return r;
}

struct BatchOps {
  using Value = Batch;
  using Bits = std::uint64_t __attribute__((vector_size(64), aligned(8)));

  SHADECHECK_BATCH_INLINE static Batch splat(double x) { return batched::splat(x); }
  SHADECHECK_BATCH_INLINE static Batch abs(const Batch& x) { return batched::abs(x); }
  SHADECHECK_BATCH_INLINE static Batch sqrt(const Batch& x) { return sqrt_lanes(x); }
  SHADECHECK_BATCH_INLINE static Batch select(const BatchBits& yes_where, const Batch& yes,
                                              const Batch& no) {
    return batched::select(yes_where, yes, no);
  }
  SHADECHECK_BATCH_INLINE static bool any(const BatchBits& m) { return batched::any(m); }
  SHADECHECK_BATCH_INLINE static bool all(const BatchBits& m) { return batched::all(m); }
  SHADECHECK_BATCH_INLINE static BatchBits finite(const Batch& x) { return batched::finite(x); }
  SHADECHECK_BATCH_INLINE static BatchBits is_nan(const Batch& x) { return batched::is_nan(x); }
  SHADECHECK_BATCH_INLINE static Bits bits(const Batch& x) { return std::bit_cast<Bits>(x); }
  SHADECHECK_BATCH_INLINE static Batch from_bits(const Bits& b) { return std::bit_cast<Batch>(b); }
};

// NOLINTEND(misc-definitions-in-headers)
