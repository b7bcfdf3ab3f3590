// frame_reference.cpp's batched fragments (per-vertex, then per-fragment programs), for
// batch_copies.inc.
#include "reference/per_vertex_batch.inc"
#include "reference/per_fragment_batch.inc"
