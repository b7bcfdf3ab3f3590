// The reference rasterizer that reproduces a backend's coverage: its rule (llvmpipe's snapped
// edge functions, softpipe's float scanlines), its subpixel bits, and the scene's culling.
#pragma once

#include "reference/rasterizer.h"
#include "runner/backend.h"
#include "scene/scene.h"

namespace shadecheck::check {

// For the backend `info` describes, drawing `scene` at its canvas size.
reference::RasterizerOptions backend_rasterizer(const runner::BackendInfo& info,
                                                const scene::Scene& scene);

}  // namespace shadecheck::check
