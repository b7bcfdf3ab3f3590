// Evaluation: the CPU reference image of one scene, the oracle the shaders are judged against.
//
// evaluate() runs the scene's LightingModel (Equations 8.1 to 8.4) the way the chapter's programs
// are structured, never reading their text:
//   vertex stage   gl_Position = u_MvpMatrix * a_Position, always in fp32 as the GPU computes it,
//                  so coverage is the backend's whatever the precision model; then either the
//                  lit colour (per-vertex programs, Listings 8.1 to 8.4) or the world position,
//                  the normalised normal-matrix-transformed normal and the base colour
//                  (per-fragment programs, Listing 8.5), in the vertex stage's precision;
//   rasterizer     coverage and GL_LESS depth for all triangles first (Rasterizer);
//   fragment stage only for pixels that won the depth test: varyings interpolated perspective-
//                  correctly (in fp32 as Mesa interpolates, or double for Exact), read in the
//                  fragment stage's precision; per-vertex programs pass the colour through,
//                  per-fragment ones normalise the normal and light the pixel;
//   framebuffer    RGBA32F: the fragment colour is stored as fp32 (not clamped: float colour
//                  buffers are not clamped).
//
// Host values (matrices, light) are doubles. Exact keeps them double; the other models see them
// as uploaded (rounded to float, then to the stage's type). Pixel rows are bottom-to-top, GL's
// order (row 0 is the bottom row, as glReadPixels returns it); flip_rows() turns an image over.
#pragma once

#include <array>
#include <optional>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "reference/precision.h"
#include "reference/rasterizer.h"
#include "scene/mesh.h"
#include "scene/scene.h"

namespace shadecheck::reference {

// What the host computes in double for one frame.
struct HostMatrices {
  glm::dmat4 model{1.0};
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};
  // Per light, its direction as uploaded to u_LightDirection (directional lights).
  std::vector<glm::dvec3> light_directions{glm::dvec3(0.0, 0.0, 1.0)};
  glm::dmat4 mvp() const { return projection * view * model; }
};

// From the scene's own helpers (scene::model_matrix and friends).
HostMatrices host_matrices(const scene::Scene& scene);

struct EvaluationOptions {
  PrecisionModel vertex_precision = PrecisionModel::Exact;
  PrecisionModel fragment_precision = PrecisionModel::Exact;
  RasterizerOptions raster;  // width and height are taken from the scene
  // Pixels (y * width + x) won by another fragment than the depth test's, the triangle's index
  // (-1: none) after each: answers GL leaves the backend (Rasterizer::set_winner).
  std::vector<std::pair<std::size_t, std::int32_t>> winners;
};

// One precision model for both stages, llvmpipe's coverage with `subpixel_bits`.
EvaluationOptions evaluation_options(PrecisionModel model, int subpixel_bits = 8);

enum class RowOrder { BottomUp, TopDown };

// What each vertex of the mesh leaves the vertex stage with (in the vertex stage's precision),
// so vertex-stage error can be measured apart from rasterisation.
struct VertexOutput {
  glm::dvec4 clip{0.0};            // gl_Position, fp32
  glm::dvec4 color{0.0};           // v_Color: the lit colour (per-vertex) or the base colour
  glm::dvec3 world_position{0.0};  // vec3(u_ModelMatrix * a_Position)
  glm::dvec3 normal{0.0};          // normalize(vec3(u_NormalMatrix * a_Normal)) (or of a_Normal)
};

struct ReferencePixel {
  glm::dvec4 rgba{0.0};        // the framebuffer's content (clear colour where not covered)
  std::int32_t triangle = -1;  // index into ReferenceImage::triangles (the drawn, clipped ones)
  bool covered = false;
  std::uint8_t flags = 0;  // PixelFlags
};

struct ReferenceImage {
  int width = 0;
  int height = 0;
  RowOrder rows = RowOrder::BottomUp;
  PrecisionModel vertex_precision = PrecisionModel::Exact;
  PrecisionModel fragment_precision = PrecisionModel::Exact;
  std::vector<ReferencePixel> pixels;  // row-major, in `rows` order
  std::vector<VertexOutput> vertices;  // one per mesh vertex
  // Per mesh vertex, how far the backend's gl_Position may be from vertices[i].clip
  // (clip_position_error()); the rasterizer was given them (coverage_band.h).
  std::vector<glm::vec4> position_errors;
  std::vector<RasterTriangle> triangles;  // after clipping, in draw order
  std::vector<std::string> messages;      // from the rasterizer (dropped triangles)

  // (x, y) in GL window coordinates (y = 0 the bottom row), whatever the storage order.
  const ReferencePixel& at(int x, int y) const {
    const int row = rows == RowOrder::BottomUp ? y : height - 1 - y;
    return pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)];
  }
  std::size_t covered_count() const;
  // The barycentrics the fragment at (x, y) was shaded with (perspective-correct, over the
  // source triangle's vertices in `source`); nothing for an uncovered pixel.
  std::optional<FragmentWeights> weights(int x, int y) const;
};

ReferenceImage evaluate(const scene::Scene& scene, const scene::Mesh& mesh,
                        const HostMatrices& host, const EvaluationOptions& options);
ReferenceImage evaluate(const scene::Scene& scene, const scene::Mesh& mesh,
                        const EvaluationOptions& options);

// For frame after frame (animation angles, many scenes): keeps its buffers between calls, so a
// frame costs the arithmetic and not the first touch of ~15 MB of fresh memory.
class Evaluator {
 public:
  Evaluator();
  // The returned image stays valid until the next call.
  const ReferenceImage& evaluate(const scene::Scene& scene, const scene::Mesh& mesh,
                                 const HostMatrices& host, const EvaluationOptions& options);
  // The last evaluation's rasterizer, for what an image does not hold (the depth rivals, the
  // undecided coverage: CoverageBand::find).
  const Rasterizer& rasterizer() const { return raster_; }

 private:
  Rasterizer raster_;
  ReferenceImage image_;
};

// Reverse the row order of any row-major buffer in place.
template <class T>
void flip_rows(std::span<T> pixels, int width, int height) {
  const auto w = static_cast<std::size_t>(width);
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom)
    for (std::size_t x = 0; x < w; ++x)
      std::swap(pixels[static_cast<std::size_t>(top) * w + x],
                pixels[static_cast<std::size_t>(bottom) * w + x]);
}

// Turn the image over (BottomUp <-> TopDown); at() keeps addressing GL window coordinates.
void flip_rows(ReferenceImage& image);

}  // namespace shadecheck::reference
