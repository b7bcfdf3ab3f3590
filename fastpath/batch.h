// Batch: eight doubles operated on side by side, one pixel per lane (the GCC and Clang vector
// extension). Each lane's operation is the IEEE double operation the scalar code performs, so a
// loop over pixels written in batches gives the scalar loop's bits, eight pixels at a time.
//
// The code on batches (batch_ops.inc and the kernels that use it) is compiled for the baseline
// x86-64, where a batch is four SSE2 pairs, inside a namespace of the file that uses it
// (batch_kernel.inc). The build passes -ffp-contract=off, so no FMA is formed on a CPU that has
// one: a fused multiply-add rounds once where the scalar code rounds twice.
#pragma once

#include <immintrin.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>

// A batch crosses a call only inside the file that defines the kernel (the functions on batches
// are inlined, or, where GCC keeps one as a call, such as the model types' constant(), local to
// that file), so the ABI GCC warns about for 64-byte vector arguments, which AVX-512 would
// change, never meets a caller built otherwise.
#pragma GCC diagnostic ignored "-Wpsabi"

#define SHADECHECK_BATCH_INLINE [[gnu::always_inline]] inline

namespace shadecheck::fastpath {

// The alignment of the lane types (kept in C arrays, as a template argument drops it): their
// elements', since every load and store of a batch is unaligned, so a structure holding batches
// needs no 64-byte alignment, nor the stack that a batch is spilled to.
inline constexpr int kBatch = 8;
using Batch = double __attribute__((vector_size(64), aligned(8)));
using BatchBits =
    std::int64_t __attribute__((vector_size(64), aligned(8)));  // comparisons give 0 or -1 per lane
using BatchFloat = float __attribute__((vector_size(32), aligned(4)));
using BatchInts = std::int32_t __attribute__((vector_size(32), aligned(4)));
using Floats16 = float __attribute__((vector_size(64), aligned(4)));

}  // namespace shadecheck::fastpath
