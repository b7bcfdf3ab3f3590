// frame_reference.cpp's batched fragments (per-vertex, then per-fragment programs), for
// fastpath/batch_kernel.inc.
// A run's last batch is stored whole (RowAnswers::kPadding).
static_assert(RowAnswers::kPadding >= kBatch);
#include "reference/batch_value_ops.inc"
#include "reference/half_batch.inc"
#include "reference/per_vertex_batch.inc"
#include "reference/per_fragment_batch.inc"
