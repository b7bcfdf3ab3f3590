// FrameReference: what the check needs of the reference at every pixel of one frame — the exact
// colour, the colour in the backend's precision and the derived bound — in one pass over rows.
//
// evaluate() and tolerance() produce the same three answers as whole images, each rasterising
// and weighting every pixel on its own and writing ~5 MB per image. A frame judged pixel by
// pixel needs none of those images: FrameReference rasterises once (coverage does not depend on
// the precision model: gl_Position is fp32 in every model), computes each fragment's weights once
// for all three answers, and hands them out a row at a time, so the comparison can consume them
// while they are still in cache, on as many threads as there are cores. The arithmetic is the
// code evaluate() and tolerance() run (stages.h, stage_inputs.h, propagation.h), with what a
// fragment reads of its triangle gathered once per triangle and, for per-vertex programs, the
// colour's interpolation written out in the same operations, so each answer is bit for bit the
// one those functions give (tests/check/compare_pass_test.cpp).
#pragma once

#include <memory>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "reference/coverage_band.h"
#include "reference/evaluate.h"
#include "reference/tolerance.h"

namespace shadecheck::fastpath {
class ThreadTeam;
}

namespace shadecheck::reference {

// One row's answers, channel by channel (a structure of arrays, so that the comparison reads a
// channel of eight pixels as one batch): the exact colour, the colour in the precision model as
// RGBA32F stores it, and the derived bound, |backend - exact| <= bound per channel. Where nothing
// is drawn row() writes only covered[x] = 0: there the framebuffer holds
// FrameReference::clear_color() exactly, in every model, and the bound is zero.
class RowAnswers {
 public:
  // Each array has kPadding values past the row's end: a run's last batch is stored whole, its
  // lanes past the run landing on pixels a later run overwrites, pixels not covered (never
  // read), or the padding.
  static constexpr std::size_t kPadding = 8;
  void resize(std::size_t width) {
    width_ = width;
    stride_ = width + kPadding;
    values_.resize(12 * stride_);
    covered_.resize(width);
  }
  std::size_t width() const { return width_; }
  double* exact(std::size_t channel) { return values_.data() + channel * stride_; }
  double* modeled(std::size_t channel) { return values_.data() + (4 + channel) * stride_; }
  double* bound(std::size_t channel) { return values_.data() + (8 + channel) * stride_; }
  const double* exact(std::size_t channel) const { return values_.data() + channel * stride_; }
  const double* modeled(std::size_t channel) const {
    return values_.data() + (4 + channel) * stride_;
  }
  const double* bound(std::size_t channel) const {
    return values_.data() + (8 + channel) * stride_;
  }
  std::uint8_t* covered() { return covered_.data(); }
  const std::uint8_t* covered() const { return covered_.data(); }
  void set(std::size_t x, const glm::dvec4& e, const glm::dvec4& m, const glm::dvec4& b) {
    for (std::size_t c = 0; c < 4; ++c) {
      exact(c)[x] = e[static_cast<int>(c)];
      modeled(c)[x] = m[static_cast<int>(c)];
      bound(c)[x] = b[static_cast<int>(c)];
    }
  }

 private:
  std::size_t width_ = 0, stride_ = 0;
  std::vector<double> values_;
  std::vector<std::uint8_t> covered_;
};

struct FrameSetup {
  RasterizerOptions raster;  // width and height are taken from the scene
  PrecisionModel vertex_model = PrecisionModel::Fp32;
  PrecisionModel fragment_model = PrecisionModel::Fp32;
  ToleranceOptions tolerance;
  // Leave the coverage of each row to cover_rows(), for a reader that takes the rows in blocks on
  // its own threads (check::PixelPass): the block's hits are then read while they are still in
  // cache. Otherwise prepare() covers every row, on this thread.
  bool defer_coverage = false;
  // Threads prepare() may share its work with: the bounds' propagation on a second while this
  // one does the rest. None: all of it on this thread.
  fastpath::ThreadTeam* team = nullptr;
};

class FrameReference {
 public:
  FrameReference();
  ~FrameReference();
  FrameReference(const FrameReference&) = delete;
  FrameReference& operator=(const FrameReference&) = delete;

  // The vertex stages (exact, modelled, bounded) and coverage, once per frame. `scene` and
  // `mesh` must outlive the rows read from this frame.
  void prepare(const scene::Scene& scene, const scene::Mesh& mesh, const HostMatrices& host,
               const FrameSetup& setup);

  int width() const { return width_; }
  int height() const { return height_; }
  const glm::dvec4& clear_color() const { return clear_color_; }
  // Covers rows [y_begin, y_end) where prepare() deferred it (FrameSetup::defer_coverage); a
  // covered row is left as it is. Threads may cover disjoint rows at once.
  void cover_rows(int y_begin, int y_end) { raster_.cover_rows(y_begin, y_end); }
  // Row y (GL window coordinates, 0 at the bottom), once covered, into `out`, resized to
  // width(). Only reads what prepare() and cover_rows() made, so several threads may read rows
  // at once.
  void row(int y, RowAnswers& out) const;

  // Each mesh vertex's outputs, exact (as ReferenceImage::vertices), and their bounds as
  // transform feedback captures them (vertex_tolerance()).
  const std::vector<VertexOutput>& exact_vertices() const { return exact_vertices_; }
  const std::vector<VertexTolerance>& vertex_bounds() const { return vertex_bounds_; }
  // Per mesh vertex, how far the backend's gl_Position may be from exact_vertices()' clip
  // (clip_position_error()).
  const std::vector<glm::vec4>& position_bounds() const { return position_bounds_; }
  const std::vector<RasterTriangle>& triangles() const { return raster_.triangles(); }
  // At these pixels (y * width + x) the fragment the backend's depth arithmetic may keep instead
  // answers (Rasterizer::take_rivals): row() evaluates it from then on. Returns how many.
  std::size_t take_rivals(std::span<const std::size_t> pixels) {
    return raster_.take_rivals(pixels);
  }
  // The pixels whose coverage, or winning fragment, the backend's window positions leave open,
  // each with the fragments that may win it (reference/coverage_band.h). Every row must be
  // covered, and no winner changed yet.
  std::vector<UndecidedPixel> undecided_pixels() const { return CoverageBand::find(raster_); }
  // Which fragment row() evaluates at a pixel (y * width + x): a triangle index, -1 for none; its
  // depth rival (PixelHit::rival); and another one, the one row() evaluates from then on.
  std::int32_t winner(std::size_t pixel) const { return raster_.hit(pixel).triangle; }
  std::int32_t rival(std::size_t pixel) const { return raster_.hit(pixel).rival; }
  void set_winner(std::size_t pixel, std::int32_t triangle) { raster_.set_winner(pixel, triangle); }
  const std::vector<std::string>& messages() const { return raster_.messages(); }

  // The stages in the model's number types: one implementation per (vertex, fragment) model pair.
  struct Stages;

 private:
  int width_ = 0, height_ = 0;
  glm::dvec4 clear_color_{0.0};
  Rasterizer raster_;
  std::vector<VertexOutput> exact_vertices_;
  std::vector<VertexTolerance> vertex_bounds_;
  std::vector<glm::vec4> position_bounds_;
  std::unique_ptr<Stages> stages_;
};

}  // namespace shadecheck::reference
