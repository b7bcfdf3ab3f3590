// The two ways of judging a frame, behind what judge_frame needs of either: the reference's
// answers at every pixel, the comparison with the backend's frame, and the winners GL leaves open
// (check/open_answers.h).
//  - FastPath: reference::FrameReference and PixelPass, one pass over the rows that rasterises
//    once and compares each row while it is in cache (docs/check-performance.md).
//  - PlainPath: reference::evaluate for the exact and the modelled image, reference::tolerance
//    for the bounds and compare_images over the three, each step the code that states it, with
//    the depth test one fragment at a time (`check --plain`).
// Both give the same figures, bit for bit: the plain path is what the fast one is held to.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "check/compare.h"
#include "reference/coverage_band.h"
#include "reference/evaluate.h"
#include "reference/frame_reference.h"
#include "reference/tolerance.h"
#include "runner/draw_request.h"

namespace shadecheck::check {

class FramePath {
 public:
  virtual ~FramePath() = default;

  // The reference for one frame of `scene`, which, with `mesh`, must outlive the judgements.
  virtual void prepare(const scene::Scene& scene, const scene::Mesh& mesh,
                       const reference::HostMatrices& host, const reference::FrameSetup& setup) = 0;
  // Every pixel of `frame` against the reference's answers for the winners as they now are;
  // `images` as PixelPass::run fills them.
  virtual Comparison compare(const runner::FrameResult& frame, const FrameImages& images) = 0;

  virtual int width() const = 0;
  virtual int height() const = 0;
  // The pixels whose coverage or winner the window positions' errors leave open; before any
  // winner is changed.
  virtual std::vector<reference::UndecidedPixel> undecided_pixels() const = 0;
  // At a pixel (y * width + x): the triangle whose fragment is judged (-1: none), its depth
  // rival (reference::PixelHit::rival), and another one to judge from then on.
  virtual std::int32_t winner(std::size_t pixel) const = 0;
  virtual std::int32_t rival(std::size_t pixel) const = 0;
  virtual void set_winner(std::size_t pixel, std::int32_t triangle) = 0;
  virtual const std::vector<reference::RasterTriangle>& triangles() const = 0;

  // Each mesh vertex's outputs, exact, their bounds as transform feedback captures them, and
  // how far the backend's gl_Position may be from the exact one.
  virtual const std::vector<reference::VertexOutput>& exact_vertices() const = 0;
  virtual const std::vector<reference::VertexTolerance>& vertex_bounds() const = 0;
  virtual const std::vector<glm::vec4>& position_bounds() const = 0;
};

class FastPath final : public FramePath {
 public:
  FastPath(reference::FrameReference& frame, PixelPass& pass) : frame_(frame), pass_(pass) {}

  void prepare(const scene::Scene& scene, const scene::Mesh& mesh,
               const reference::HostMatrices& host, const reference::FrameSetup& setup) override {
    frame_.prepare(scene, mesh, host, setup);
  }
  Comparison compare(const runner::FrameResult& frame, const FrameImages& images) override {
    return pass_.run(frame, frame_, images);
  }
  int width() const override { return frame_.width(); }
  int height() const override { return frame_.height(); }
  std::vector<reference::UndecidedPixel> undecided_pixels() const override {
    return frame_.undecided_pixels();
  }
  std::int32_t winner(std::size_t pixel) const override { return frame_.winner(pixel); }
  std::int32_t rival(std::size_t pixel) const override { return frame_.rival(pixel); }
  void set_winner(std::size_t pixel, std::int32_t triangle) override {
    frame_.set_winner(pixel, triangle);
  }
  const std::vector<reference::RasterTriangle>& triangles() const override {
    return frame_.triangles();
  }
  const std::vector<reference::VertexOutput>& exact_vertices() const override {
    return frame_.exact_vertices();
  }
  const std::vector<reference::VertexTolerance>& vertex_bounds() const override {
    return frame_.vertex_bounds();
  }
  const std::vector<glm::vec4>& position_bounds() const override {
    return frame_.position_bounds();
  }

 private:
  reference::FrameReference& frame_;
  PixelPass& pass_;
};

class PlainPath final : public FramePath {
 public:
  void prepare(const scene::Scene& scene, const scene::Mesh& mesh,
               const reference::HostMatrices& host, const reference::FrameSetup& setup) override;
  Comparison compare(const runner::FrameResult& frame, const FrameImages& images) override;
  int width() const override { return exact().width; }
  int height() const override { return exact().height; }
  std::vector<reference::UndecidedPixel> undecided_pixels() const override { return undecided_; }
  std::int32_t winner(std::size_t pixel) const override;
  std::int32_t rival(std::size_t pixel) const override;
  void set_winner(std::size_t pixel, std::int32_t triangle) override;
  const std::vector<reference::RasterTriangle>& triangles() const override {
    return exact().triangles;
  }
  const std::vector<reference::VertexOutput>& exact_vertices() const override {
    return exact().vertices;
  }
  const std::vector<reference::VertexTolerance>& vertex_bounds() const override {
    return vertex_bounds_;
  }
  const std::vector<glm::vec4>& position_bounds() const override { return exact().position_errors; }

 private:
  const reference::ReferenceImage& exact() const { return *exact_image_; }
  // The images and bounds for the winners as they now are.
  void evaluate();

  const scene::Scene* scene_ = nullptr;
  const scene::Mesh* mesh_ = nullptr;
  reference::HostMatrices host_;
  reference::EvaluationOptions exact_options_, model_options_;
  reference::ToleranceOptions tolerance_;
  reference::Evaluator exact_evaluator_, model_evaluator_;
  const reference::ReferenceImage* exact_image_ = nullptr;
  const reference::ReferenceImage* model_image_ = nullptr;
  reference::ToleranceImage bounds_;
  std::vector<reference::VertexTolerance> vertex_bounds_;
  std::vector<reference::UndecidedPixel> undecided_;
  std::vector<std::pair<std::size_t, std::int32_t>> winners_;  // set_winner()'s, ascending by pixel
  bool stale_ = false;  // winners_ changed since the last evaluate()
};

}  // namespace shadecheck::check
