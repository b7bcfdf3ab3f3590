// The coverage the inputs cannot decide. The backend's gl_Position is within the vertex stage's
// error bound of the reference's, not equal to it, and its divide and viewport transform round in
// their own order: its window positions are within a derived distance of the reference's
// (WindowVertex::error_x, error_y). Where moving the vertices within that distance, then
// snapping them as the backend does, changes whether a triangle covers a pixel centre (or which
// triangle wins it), GL leaves either answer to the backend. Such a pixel is *undecided*, and
// the check accepts any of the fragments that may win it.
//
// On llvmpipe a vertex's snapped position is certain unless its window position lies within its
// error of a rounding boundary of the 1/256-pixel grid (a few percent of vertices), so the band is
// empty for most triangles and a few pixels along an edge for the rest. On softpipe, which walks
// float edges, every edge is uncertain by its error, a few ten-thousandths of a pixel, and a pixel
// centre lies that close to an edge about once per frame.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "reference/rasterizer.h"
#include "reference/vector.h"

namespace shadecheck::reference {

// gl_Position = mvp * position in fp32, summed in any order with or without fused multiply-adds,
// as a backend may: per component, how far its result may be from the reference's own fp32 one.
glm::vec4 clip_position_error(const Mat4<float>& mvp, const Vec4<float>& position);

// A vertex the clipper makes from the source triangle's corners with `weights`: their errors,
// weighted, and as much again for the intersection's own arithmetic.
glm::vec4 clipped_position_error(const std::array<double, 3>& weights,
                                 const std::array<glm::vec4, 3>& corner_errors);

// A clip-space error through the divide by w and the viewport transform x * scale + translate:
// how far the backend's window x and y may be from the reference's.
glm::vec2 window_error(const glm::vec4& clip, const glm::vec4& clip_error, glm::vec2 scale,
                       glm::vec2 translate);

// How far, relatively, the backend's 1/w may be from the reference's fp32 1.0f / w when its w is
// within `w_error` of w: (e / (|w| - e)), then its reciprocal's 2.5 ULP and the reference's 0.5.
// Infinite where w's error could reach zero.
float inverse_w_error(float w, float w_error);

// llvmpipe's snapping of a window coordinate to the subpixel grid (lp_setup_tri.c), in units
// of 1 / 2^bits of a pixel from the first pixel centre.
std::int64_t snap(float window_coordinate, int subpixel_bits);

struct UndecidedPixel {
  std::size_t pixel = 0;  // y * width + x
  // The fragments that may win it, the reference's own first: indices into
  // Rasterizer::triangles(), -1 for none (the clear colour). At least two.
  std::vector<std::int32_t> candidates;
};

class CoverageBand {
 public:
  // Every undecided pixel of the raster's last draw, ascending; every row must be covered.
  static std::vector<UndecidedPixel> find(const Rasterizer& raster);

 private:
  // A triangle's rows as its vertices move within their errors: the pixels it covers in some
  // placement, [possible_first, possible_end), and in every one, [certain_first, certain_end).
  struct RowSpans {
    int possible_first, possible_end, certain_first, certain_end;
  };
  struct Uncertain {
    int y_begin = 0;
    std::vector<RowSpans> rows;
  };
  static bool uncertain(const Rasterizer& raster, const RasterTriangle& triangle);
  static Uncertain spans(const Rasterizer& raster, const RasterTriangle& triangle);
  // 0: not covered in any placement; 1: in some; 2: in every one.
  static int covers(const Rasterizer& raster, std::size_t triangle, const Uncertain* spans, int x,
                    int y);
};

}  // namespace shadecheck::reference
