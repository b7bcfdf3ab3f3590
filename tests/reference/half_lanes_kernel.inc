// half_round_test.cpp's kernel on batches: half_batch.inc's round_half of floats over an array,
// eight lanes at a time (fastpath/batch_kernel.inc). n is a multiple of eight.
#include "reference/batch_value_ops.inc"
#include "reference/half_batch.inc"
// NOLINTBEGIN(misc-definitions-in-headers)
void round_floats(const float* in, float* out, std::size_t n) {
  for (std::size_t i = 0; i < n; i += kBatch) {
    BatchFloat x;
    std::memcpy(&x, in + i, sizeof x);
    x = round_half(x);
    std::memcpy(out + i, &x, sizeof x);
  }
}
// NOLINTEND(misc-definitions-in-headers)
