#include "check/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "check/error_stats.h"

namespace shadecheck::check {

double ErrorStats::max_abs_error() const { return *std::max_element(max_abs.begin(), max_abs.end()); }

using detail::StatsBuilder;

void compare_vertices(const runner::FrameResult& frame, const std::vector<reference::VertexOutput>& exact,
                      bool per_fragment, const std::vector<reference::VertexTolerance>* bounds, Comparison& out,
                      const std::vector<glm::vec4>* position_bounds) {
  StatsBuilder stats(true, bounds != nullptr);
  auto add = [&](const runner::CapturedVarying* v, auto exact_of, auto bound_of, int components) {
    if (v == nullptr || v->components < components) return;
    const std::size_t n = std::min(exact.size(), v->values.size() / static_cast<std::size_t>(v->components));
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec4 e = exact_of(exact[i]);
      const glm::dvec4 b = bounds && i < bounds->size() ? bound_of((*bounds)[i]) : glm::dvec4(std::numeric_limits<double>::infinity());
      for (int c = 0; c < components; ++c) stats.add(c, v->at(i, c), e[c], b[c]);
      stats.end_value();
      out.vertex_values_compared += static_cast<std::size_t>(components);
    }
  };
  if (per_fragment) {
    add(frame.varying("v_Normal"), [](const reference::VertexOutput& o) { return glm::dvec4(o.normal, 0.0); },
        [](const reference::VertexTolerance& t) { return glm::dvec4(t.normal, 0.0); }, 3);
    add(frame.varying("v_Position"), [](const reference::VertexOutput& o) { return glm::dvec4(o.world_position, 0.0); },
        [](const reference::VertexTolerance& t) { return glm::dvec4(t.world_position, 0.0); }, 3);
  } else {
    add(frame.varying("v_Color"), [](const reference::VertexOutput& o) { return o.color; },
        [](const reference::VertexTolerance& t) { return t.color; }, 4);
  }
  out.vertices = stats.finish();
  // gl_Position is in clip space, not a colour's or a normal's units: figures of its own.
  if (position_bounds == nullptr) return;
  StatsBuilder positions(true, true);
  if (const runner::CapturedVarying* v = frame.varying("gl_Position"); v != nullptr && v->components >= 4) {
    const std::size_t n = std::min({exact.size(), position_bounds->size(), v->values.size() / 4});
    for (std::size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 4; ++c)
        positions.add(c, v->at(i, c), exact[i].clip[c], static_cast<double>((*position_bounds)[i][c]));
      positions.end_value();
    }
  }
  out.positions = positions.finish();
}

Comparison compare_frame(const runner::FrameResult& frame, const reference::ReferenceImage& exact,
                         const reference::ReferenceImage& model, const reference::ToleranceImage& bounds,
                         bool per_fragment, const std::vector<reference::VertexTolerance>* vertex_bounds) {
  Comparison out;
  StatsBuilder vs_exact(true), vs_model(false), model_exact(false);
  double worst_ratio = -1.0;
  std::array<double, 4> signed_sum{}, bound_sum{};
  for (int y = 0; y < exact.height; ++y) {
    for (int x = 0; x < exact.width; ++x) {
      const auto backend = frame.pixel(x, y);
      const bool backend_covered = backend[3] != kCoverageSentinelAlpha;
      const auto& ref = exact.at(x, y);
      if (backend_covered != ref.covered) {
        ++out.coverage_mismatches;
        continue;
      }
      if (!ref.covered) continue;
      ++out.pixels_compared;
      const glm::dvec4& bound = bounds.at(x, y);
      const glm::dvec4& m = model.at(x, y).rgba;
      for (int c = 0; c < 4; ++c) {
        const double observed = backend[static_cast<std::size_t>(c)];
        vs_exact.add(c, observed, ref.rgba[c], bound[c]);
        vs_model.add(c, observed, m[c], bound[c]);
        model_exact.add(c, m[c], ref.rgba[c], bound[c]);
        signed_sum[static_cast<std::size_t>(c)] += observed - ref.rgba[c];
        bound_sum[static_cast<std::size_t>(c)] += bound[c];
        const double err = std::fabs(observed - ref.rgba[c]);
        const double ratio = std::isnan(err) ? std::numeric_limits<double>::infinity() : err / std::max(bound[c], 1e-30);
        if (ratio > worst_ratio) {
          worst_ratio = ratio;
          out.worst = {x, y, c, observed, ref.rgba[c], bound[c]};
        }
      }
      vs_exact.end_value();
      vs_model.end_value();
      model_exact.end_value();
    }
  }
  out.pixels = vs_exact.finish();
  out.pixels_vs_model = vs_model.finish();
  out.model_vs_exact = model_exact.finish();
  for (std::size_t c = 0; c < 4; ++c) {
    out.mean_signed[c] = out.pixels_compared ? signed_sum[c] / static_cast<double>(out.pixels_compared) : 0.0;
    out.max_bound[c] = bounds.max_bound[static_cast<int>(c)];
    out.mean_bound[c] = out.pixels_compared ? bound_sum[c] / static_cast<double>(out.pixels_compared) : 0.0;
  }
  compare_vertices(frame, exact.vertices, per_fragment, vertex_bounds, out);
  return out;
}

std::vector<float> error_image(const runner::FrameResult& frame, const reference::ReferenceImage& exact) {
  std::vector<float> err(static_cast<std::size_t>(exact.width) * static_cast<std::size_t>(exact.height), 0.0F);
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
          e = std::max(e, static_cast<float>(std::fabs(backend[static_cast<std::size_t>(c)] - ref.rgba[c])));
        }
      }
      err[static_cast<std::size_t>(y) * static_cast<std::size_t>(exact.width) + static_cast<std::size_t>(x)] = e;
    }
  }
  return err;
}

}  // namespace shadecheck::check
