// A file's code on batches (batch.h): define SHADECHECK_BATCH_KERNEL as the kernel's path, then
// include this inside the file's anonymous namespace. The kernel's functions are then
// batched::f: the namespace keeps the operations on batches (abs, select, ...) from hiding the
// file's own functions of those names.
namespace batched {
#include "fastpath/batch_ops.inc"
#include SHADECHECK_BATCH_KERNEL
}  // namespace batched
#undef SHADECHECK_BATCH_KERNEL
