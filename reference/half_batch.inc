// The fp16 model's rounding (precision.h's round_to_binary16) on batches, for the kernels that
// evaluate in that model: included in a kernel after batch_value_ops.inc; no include guard, no
// includes.
// NOLINTBEGIN(misc-definitions-in-headers)

SHADECHECK_BATCH_INLINE Batch round_half(const Batch& x) { return round_to_binary16<BatchOps>(x); }
// The same rounding of floats, each result a float (every binary16 is one), through double.
SHADECHECK_BATCH_INLINE BatchFloat round_half(const BatchFloat& x) {
  return to_floats(round_half(to_doubles(x)));
}

// NOLINTEND(misc-definitions-in-headers)
