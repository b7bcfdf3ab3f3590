#include "check/frame_path.h"

#include <algorithm>

namespace shadecheck::check {

void PlainPath::prepare(const scene::Scene& scene, const scene::Mesh& mesh,
                        const reference::HostMatrices& host, const reference::FrameSetup& setup) {
  scene_ = &scene;
  mesh_ = &mesh;
  host_ = host;
  tolerance_ = setup.tolerance;
  exact_options_ = {};
  exact_options_.raster = setup.raster;
  exact_options_.raster.batched_depth =
      false;  // the depth test as GL states it, fragment by fragment
  model_options_ = exact_options_;
  model_options_.vertex_precision = setup.vertex_model;
  model_options_.fragment_precision = setup.fragment_model;
  winners_.clear();
  evaluate();
  undecided_ = reference::CoverageBand::find(exact_evaluator_.rasterizer());
  vertex_bounds_ = reference::vertex_tolerance(scene, mesh, host, exact(), tolerance_);
}

void PlainPath::evaluate() {
  exact_options_.winners = winners_;
  model_options_.winners = winners_;
  // The model's image first: the exact one stays the last evaluation, whose rasterizer
  // rival() reads (the two draw the same triangles).
  model_image_ = &model_evaluator_.evaluate(*scene_, *mesh_, host_, model_options_);
  exact_image_ = &exact_evaluator_.evaluate(*scene_, *mesh_, host_, exact_options_);
  reference::tolerance(*scene_, *mesh_, host_, exact(), tolerance_, bounds_);
  stale_ = false;
}

std::int32_t PlainPath::winner(std::size_t pixel) const {
  return pixel < exact().pixels.size() ? exact().pixels[pixel].triangle : -1;
}

std::int32_t PlainPath::rival(std::size_t pixel) const {
  const reference::Rasterizer& raster = exact_evaluator_.rasterizer();
  return pixel < raster.pixels() ? raster.hit(pixel).rival : -1;
}

void PlainPath::set_winner(std::size_t pixel, std::int32_t triangle) {
  const auto at = std::lower_bound(
      winners_.begin(), winners_.end(), pixel,
      [](const std::pair<std::size_t, std::int32_t>& w, std::size_t p) { return w.first < p; });
  if (at != winners_.end() && at->first == pixel)
    at->second = triangle;
  else
    winners_.insert(at, {pixel, triangle});
  stale_ = true;
}

Comparison PlainPath::compare(const runner::FrameResult& frame, const FrameImages& images) {
  if (stale_) evaluate();
  const Comparison c = compare_images(frame, exact(), *model_image_, bounds_, images);
  const auto pixels = static_cast<std::size_t>(width()) * static_cast<std::size_t>(height());
  // The pass leaves the bound image as it was for a frame of another size.
  const bool same_size =
      frame.width == width() && frame.height == height() && frame.rgba.size() >= pixels * 4;
  if (images.bounds != nullptr && same_size) *images.bounds = bounds_;
  return c;
}

}  // namespace shadecheck::check
