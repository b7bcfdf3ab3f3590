// Coverage as Mesa's draw module leaves it. llvmpipe runs the draw module with clipping on and no
// guard band (lp_context.c: "initial state for clipping - enabled, with no guardband"; softpipe
// keeps draw's default, also none), so a triangle that crosses the viewport is clipped in clip
// space (draw_pipe_clip.c) and the new vertices are snapped to the subpixel grid like any other:
// along a clipped edge coverage can move by up to half a subpixel step. The reference's
// rasterizer clips x and y only at a guard band of 2^14 pixels, so it keeps the original edge.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "reference/rasterizer.h"

namespace shadecheck::extremes {

// draw_pipe_clip.c's do_clip_tri on one triangle: Sutherland-Hodgman against the planes that
// some vertex is outside of, in the draw module's order (x <= w, x >= -w, y <= w, y >= -w,
// z >= -w, z <= w), each new vertex interpolated from the outside one in float. The polygon left,
// its first vertices the triangle's own when nothing was clipped.
std::vector<glm::vec4> viewport_clip(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c);

// Which pixels (row 0 at the bottom, nonzero where covered) the triangles cover once clipped as
// above and fanned as draw's emit_poly fans them, with `raster`'s coverage rule and depth test.
std::vector<unsigned char> viewport_clipped_coverage(std::span<const glm::vec4> clip_positions,
                                                     std::span<const std::uint32_t> indices,
                                                     const reference::RasterizerOptions& raster);

}  // namespace shadecheck::extremes
