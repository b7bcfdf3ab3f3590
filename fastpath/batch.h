// Batch: eight doubles operated on side by side, one pixel per lane (the GCC and Clang vector
// extension). Each lane's operation is the IEEE double operation the scalar code performs, so a
// loop over pixels written in batches gives the scalar loop's bits, eight pixels at a time.
//
// The code on batches (batch_ops.inc and the kernels that use it) is compiled twice in the file
// that uses it (batch_copies.inc): once for the baseline, where a batch is four SSE2 pairs, and
// once inside `#pragma GCC target("arch=x86-64-v4")`, which the file calls where the CPU has
// AVX-512 (has_x86_64_v4()). The whole text must be inside the pragma: GCC lowers a function's
// vector comparisons for the instruction set it was defined under, so an inlined baseline helper,
// or target_clones, leaves one branch per lane. The build passes -ffp-contract=off, so neither copy
// forms an FMA: a fused multiply-add rounds once where the scalar code rounds twice.
#pragma once

#include <immintrin.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>

// A batch crosses a call only inside one copy (the functions on batches are inlined, or, where
// GCC keeps one as a call, such as the model types' constant(), compiled in that copy alone), so
// the ABI GCC warns about for 64-byte vector arguments, which differs between the instruction
// sets, never meets a caller of the other set.
#pragma GCC diagnostic ignored "-Wpsabi"

#define SHADECHECK_BATCH_INLINE [[gnu::always_inline]] inline

namespace shadecheck::fastpath {

// The alignment of the lane types (kept in C arrays, as a template argument drops it): a vector
// type's natural alignment depends on the instruction set a function is compiled for, and both
// copies must agree on the layout of every structure holding batches (the loads are unaligned).
inline constexpr int kBatch = 8;
using Batch = double __attribute__((vector_size(64), aligned(8)));
using BatchBits =
    std::int64_t __attribute__((vector_size(64), aligned(8)));  // comparisons give 0 or -1 per lane
using BatchFloat = float __attribute__((vector_size(32), aligned(4)));
using BatchInts = std::int32_t __attribute__((vector_size(32), aligned(4)));
using Floats16 = float __attribute__((vector_size(64), aligned(4)));

// Whether the x86-64-v4 copy runs: the CPU has AVX-512 F, BW, CD, DQ and VL, the baseline copy
// has not been asked for (tests run both copies on machines that have the first), and the build
// is not under AddressSanitizer (batch.cpp says why).
bool has_x86_64_v4();
void use_baseline_batches(bool baseline);

}  // namespace shadecheck::fastpath
