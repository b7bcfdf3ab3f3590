// Clipping to the view volume as Mesa's draw module does it for llvmpipe and softpipe.
//
// Both drivers run the draw module with clipping on and no guard band (lp_context.c: "initial
// state for clipping - enabled, with no guardband"; softpipe keeps draw's default, also none),
// so a triangle with a vertex outside -w <= x, y, z <= w is clipped in clip space
// (draw_pipe_clip.c's do_clip_tri) and its new vertices are snapped to the subpixel grid like
// any other: along a clipped edge coverage can move by up to half a subpixel step, so the
// reference must clip where the backend does, in the same float arithmetic.
#pragma once

#include <array>

#include <glm/glm.hpp>

namespace shadecheck::reference {

struct ClipVertex {
  glm::vec4 clip{0.0F};
  std::array<double, 3> weights{};  // over the source triangle's three vertices
};

// Sutherland-Hodgman on a triangle against six planes leaves at most 3 + 6 vertices.
struct ClippedPolygon {
  std::array<ClipVertex, 9> v{};
  int count = 0;
  bool clipped = false;  // some vertex was outside, so the vertices are new ones
};

// The planes some vertex is outside of, in draw's order (x <= w, x >= -w, y <= w, y >= -w,
// z >= -w, z <= w), each new vertex interpolated from the outside one towards the inside one in
// float (clip space is linear in the attributes, so the weights follow exactly). A triangle
// wholly inside comes back as it is; nothing comes back when it is wholly outside, or when a
// plane distance is not finite (draw discards those).
ClippedPolygon clip_to_view_volume(const std::array<ClipVertex, 3>& triangle);

// The planes a vertex is outside of, bit p for plane p in the order above: a triangle whose three
// vertices give 0 is inside, and clip_to_view_volume() would return it as it is.
unsigned outside_planes(const glm::vec4& clip);

}  // namespace shadecheck::reference
