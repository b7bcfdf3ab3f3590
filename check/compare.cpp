#include "check/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "check/error_stats.h"

namespace shadecheck::check {

double ErrorStats::max_abs_error() const {
  return *std::max_element(max_abs.begin(), max_abs.end());
}

using detail::Detail;
using detail::Judging;
using detail::StatsBuilder;

void compare_vertices(const runner::FrameResult& frame,
                      const std::vector<reference::VertexOutput>& exact, bool per_fragment,
                      const std::vector<reference::VertexTolerance>* bounds, Comparison& out,
                      const std::vector<glm::vec4>* position_bounds,
                      const VertexOutputNames& names) {
  StatsBuilder stats(Detail::Full,
                     bounds != nullptr ? Judging::AgainstBounds : Judging::MeasuredOnly);
  auto add = [&](const std::string& name, auto exact_of, auto bound_of, int components) {
    const runner::CapturedVarying* v = name.empty() ? nullptr : frame.varying(name);
    if (v == nullptr || v->components < components) return;
    const std::size_t n =
        std::min(exact.size(), v->values.size() / static_cast<std::size_t>(v->components));
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec4 e = exact_of(exact[i]);
      const glm::dvec4 b = bounds && i < bounds->size()
                               ? bound_of((*bounds)[i])
                               : glm::dvec4(std::numeric_limits<double>::infinity());
      for (int c = 0; c < components; ++c) stats.add(c, v->at(i, c), e[c], b[c]);
      stats.end_value();
      out.vertex_values_compared += static_cast<std::size_t>(components);
    }
  };
  if (per_fragment) {
    add(
        names.normal, [](const reference::VertexOutput& o) { return glm::dvec4(o.normal, 0.0); },
        [](const reference::VertexTolerance& t) { return glm::dvec4(t.normal, 0.0); }, 3);
    add(
        names.position,
        [](const reference::VertexOutput& o) { return glm::dvec4(o.world_position, 0.0); },
        [](const reference::VertexTolerance& t) { return glm::dvec4(t.world_position, 0.0); }, 3);
  } else {
    add(
        names.color, [](const reference::VertexOutput& o) { return o.color; },
        [](const reference::VertexTolerance& t) { return t.color; }, 4);
  }
  out.vertices = stats.finish();
  // gl_Position is in clip space, not a colour's or a normal's units: figures of its own.
  if (position_bounds == nullptr) return;
  StatsBuilder positions(Detail::Full, Judging::AgainstBounds);
  if (const runner::CapturedVarying* v = frame.varying("gl_Position");
      v != nullptr && v->components >= 4) {
    const std::size_t n = std::min({exact.size(), position_bounds->size(), v->values.size() / 4});
    for (std::size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 4; ++c)
        positions.add(c, v->at(i, c), exact[i].clip[c],
                      static_cast<double>((*position_bounds)[i][c]));
      positions.end_value();
    }
  }
  out.positions = positions.finish();
}

namespace {

// The means' sums in the pass's order (PixelPass: blocks of kSumBlockRows rows, runs in batches
// of kSumLanes), one value at a time: a block's pixels that the pass judges in a batch are added
// into the lane it gives them, the others into a sum of their own, in scan order; a block's sum
// is that sum and then the lanes' in order, and the frame's the blocks' in block order. So both
// paths form every sum of the same values in the same order and give the same bits.
struct PassOrderSums {
  std::array<double, 4> signed_sum{}, bound_sum{};
  std::array<std::array<double, kSumLanes>, 4> signed_lanes{}, bound_lanes{};
  std::array<double, 4> signed_total{}, bound_total{};  // finish()'s
  // Per block ended: the builders' sums (vs exact, vs the model, the model vs exact), then the
  // signed errors' and the bounds', each per channel.
  std::vector<std::array<double, 20>> blocks;

  void end_block(StatsBuilder& vs_exact, StatsBuilder& vs_model, StatsBuilder& model_exact) {
    std::array<double, 20>& b = blocks.emplace_back();
    for (std::size_t c = 0; c < 4; ++c) {
      b[c] = vs_exact.take_sum(c);
      b[4 + c] = vs_model.take_sum(c);
      b[8 + c] = model_exact.take_sum(c);
      double s = signed_sum[c], t = bound_sum[c];
      for (std::size_t i = 0; i < kSumLanes; ++i) {
        s += signed_lanes[c][i];
        t += bound_lanes[c][i];
      }
      b[12 + c] = s;
      b[16 + c] = t;
      signed_sum[c] = bound_sum[c] = 0.0;
      signed_lanes[c] = {};
      bound_lanes[c] = {};
    }
  }
  void finish(StatsBuilder& vs_exact, StatsBuilder& vs_model, StatsBuilder& model_exact) {
    for (const auto& b : blocks)
      for (std::size_t c = 0; c < 4; ++c) {
        vs_exact.add_sum(c, b[c]);
        vs_model.add_sum(c, b[4 + c]);
        model_exact.add_sum(c, b[8 + c]);
        signed_total[c] += b[12 + c];
        bound_total[c] += b[16 + c];
      }
  }
};

}  // namespace

Comparison compare_images(const runner::FrameResult& frame, const reference::ReferenceImage& exact,
                          const reference::ReferenceImage& model,
                          const reference::ToleranceImage& bounds, const FrameImages& images) {
  Comparison out;
  if (images.beyond) images.beyond->clear();
  if (images.mismatched) images.mismatched->clear();
  const auto w = static_cast<std::size_t>(exact.width);
  const std::size_t pixels = w * static_cast<std::size_t>(exact.height);
  if (frame.width != exact.width || frame.height != exact.height ||
      frame.rgba.size() < pixels * 4) {
    out.coverage_mismatches = pixels;  // a frame of another size matches nothing
    return out;
  }
  if (images.reference_rgba) images.reference_rgba->resize(pixels * 4);
  if (images.error) images.error->resize(pixels);
  if (images.model_rgba) images.model_rgba->resize(pixels * 4);
  StatsBuilder vs_exact(Detail::Full), vs_model(Detail::Summary), model_exact(Detail::Summary);
  PassOrderSums sums;
  double worst_ratio = -1.0;
  const auto drawn = [&](int x, int y) { return frame.pixel(x, y)[3] != kCoverageSentinelAlpha; };
  // Pixel (x, y), covered in both images; `lane` is the pass's for a pixel it judges in a batch,
  // kSumLanes for one it judges alone. Returns the heatmap's error.
  const auto judge = [&](int x, int y, std::size_t lane) {
    const auto backend = frame.pixel(x, y);
    const reference::ReferencePixel& ref = exact.at(x, y);
    const glm::dvec4& bound = bounds.at(x, y);
    const glm::dvec4& m = model.at(x, y).rgba;
    ++out.pixels_compared;
    float error = 0.0F;
    for (int c = 0; c < 4; ++c) {
      const auto ch = static_cast<std::size_t>(c);
      const double observed = backend[ch];
      if (lane < kSumLanes) {
        vs_exact.add_in_lane(c, observed, ref.rgba[c], bound[c], lane);
        vs_model.add_in_lane(c, observed, m[c], bound[c], lane);
        model_exact.add_in_lane(c, m[c], ref.rgba[c], bound[c], lane);
        sums.signed_lanes[ch][lane] += observed - ref.rgba[c];
        sums.bound_lanes[ch][lane] += bound[c];
      } else {
        vs_exact.add(c, observed, ref.rgba[c], bound[c]);
        vs_model.add(c, observed, m[c], bound[c]);
        model_exact.add(c, m[c], ref.rgba[c], bound[c]);
        sums.signed_sum[ch] += observed - ref.rgba[c];
        sums.bound_sum[ch] += bound[c];
      }
      const double err = std::fabs(observed - ref.rgba[c]);
      const double ratio = std::isnan(err) ? std::numeric_limits<double>::infinity()
                                           : err / std::max(bound[c], 1e-30);
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        out.worst = {x, y, c, observed, ref.rgba[c], bound[c]};
      }
      if (c < 3) error = std::max(error, static_cast<float>(err));
    }
    const std::size_t index = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
    if (vs_exact.end_value() && images.beyond) images.beyond->push_back(index);
    vs_model.end_value();
    model_exact.end_value();
    return error;
  };
  for (int y = 0; y < exact.height; ++y) {
    // Runs of pixels alike in coverage, as the pass takes them: one covered in both images goes
    // in batches from its start, its last pixels (fewer than a batch) one by one.
    for (int x = 0; x < exact.width;) {
      const bool covered = exact.at(x, y).covered, backend_covered = drawn(x, y);
      int end = x + 1;
      while (end < exact.width && exact.at(end, y).covered == covered &&
             drawn(end, y) == backend_covered)
        ++end;
      const int batched_end =
          x + (end - x) / static_cast<int>(kSumLanes) * static_cast<int>(kSumLanes);
      for (int px = x; px < end; ++px) {
        const std::size_t index = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(px);
        if (images.reference_rgba)
          for (std::size_t c = 0; c < 4; ++c)
            (*images.reference_rgba)[4 * index + c] =
                static_cast<float>(exact.at(px, y).rgba[static_cast<int>(c)]);
        // The model's image holds the clear colour where it draws nothing, as the exact one.
        if (images.model_rgba)
          for (std::size_t c = 0; c < 4; ++c)
            (*images.model_rgba)[4 * index + c] =
                static_cast<float>(model.at(px, y).rgba[static_cast<int>(c)]);
        float error = 0.0F;
        if (covered != backend_covered) {
          ++out.coverage_mismatches;
          if (images.mismatched) images.mismatched->push_back(index);
          error = std::numeric_limits<float>::infinity();  // the heatmap's coverage colour
        } else if (covered) {
          error = judge(
              px, y, px < batched_end ? static_cast<std::size_t>(px - x) % kSumLanes : kSumLanes);
        }
        if (images.error) (*images.error)[index] = error;
      }
      x = end;
    }
    if ((y + 1) % kSumBlockRows == 0 || y + 1 == exact.height)
      sums.end_block(vs_exact, vs_model, model_exact);
  }
  sums.finish(vs_exact, vs_model, model_exact);
  out.pixels = vs_exact.finish();
  out.pixels_vs_model = vs_model.finish();
  out.model_vs_exact = model_exact.finish();
  for (std::size_t c = 0; c < 4; ++c) {
    const auto n = static_cast<double>(out.pixels_compared);
    out.mean_signed[c] = out.pixels_compared ? sums.signed_total[c] / n : 0.0;
    out.max_bound[c] = bounds.max_bound[static_cast<int>(c)];
    out.mean_bound[c] = out.pixels_compared ? sums.bound_total[c] / n : 0.0;
  }
  return out;
}

Comparison compare_frame(const runner::FrameResult& frame, const reference::ReferenceImage& exact,
                         const reference::ReferenceImage& model,
                         const reference::ToleranceImage& bounds, bool per_fragment,
                         const std::vector<reference::VertexTolerance>* vertex_bounds) {
  Comparison out = compare_images(frame, exact, model, bounds, FrameImages{});
  compare_vertices(frame, exact.vertices, per_fragment, vertex_bounds, out);
  return out;
}

std::vector<float> error_image(const runner::FrameResult& frame,
                               const reference::ReferenceImage& exact) {
  std::vector<float> err(
      static_cast<std::size_t>(exact.width) * static_cast<std::size_t>(exact.height), 0.0F);
  for (int y = 0; y < exact.height; ++y) {
    for (int x = 0; x < exact.width; ++x) {
      const auto backend = frame.pixel(x, y);
      const auto& ref = exact.at(x, y);
      const bool backend_covered = backend[3] != kCoverageSentinelAlpha;
      float e = 0.0F;
      if (backend_covered != ref.covered) {
        e = std::numeric_limits<float>::infinity();  // shown as the coverage colour
      } else if (ref.covered) {
        for (int c = 0; c < 3; ++c) {
          e = std::max(
              e, static_cast<float>(std::fabs(backend[static_cast<std::size_t>(c)] - ref.rgba[c])));
        }
      }
      err[static_cast<std::size_t>(y) * static_cast<std::size_t>(exact.width) +
          static_cast<std::size_t>(x)] = e;
    }
  }
  return err;
}

}  // namespace shadecheck::check
