#include "check/backend_rasterizer.h"

namespace shadecheck::check {

reference::RasterizerOptions backend_rasterizer(const runner::BackendInfo& info,
                                                const scene::Scene& scene) {
  const bool softpipe = info.renderer.find("softpipe") != std::string::npos;
  auto options = softpipe ? reference::softpipe_rasterizer(scene.width, scene.height)
                          : reference::llvmpipe_rasterizer(scene.width, scene.height);
  // softpipe's scanline walk does not snap, whatever GL_SUBPIXEL_BITS it reports.
  if (!softpipe && info.subpixel_bits > 0) options.subpixel_bits = info.subpixel_bits;
  options.cull_face = scene.cull_face;
  return options;
}

}  // namespace shadecheck::check
