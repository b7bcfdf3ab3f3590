// The two copies of a file's code on batches (fastpath/batch.h): define SHADECHECK_BATCH_KERNEL
// as the kernel's path, then include this inside the file's anonymous namespace. The kernel's
// functions are then baseline::f and x86_64_v4::f; the file calls the second where
// has_x86_64_v4().
// SHADECHECK_BATCH_AVX512 says which copy is being compiled, for the few operations written with
// the instruction set's intrinsics (GCC 12 does not update __AVX512F__ under the pragma).
namespace baseline {
#define SHADECHECK_BATCH_AVX512 0
#include "fastpath/batch_ops.inc"
#include SHADECHECK_BATCH_KERNEL
#undef SHADECHECK_BATCH_AVX512
}  // namespace baseline
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v4")
namespace x86_64_v4 {
#define SHADECHECK_BATCH_AVX512 1
#include "fastpath/batch_ops.inc"
#include SHADECHECK_BATCH_KERNEL
#undef SHADECHECK_BATCH_AVX512
}  // namespace x86_64_v4
#pragma GCC pop_options
#undef SHADECHECK_BATCH_KERNEL
