#include "check/port_compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace shadecheck::check {

double PortVsOriginal::max_abs() const {
  return *std::max_element(max_abs_rgba.begin(), max_abs_rgba.end());
}

namespace {

constexpr const char* kChannels[] = {"red", "green", "blue", "alpha"};

bool covered(const float* pixel) { return pixel[3] != kCoverageSentinelAlpha; }

double bound_at(const reference::ToleranceImage& bounds, int x, int y, int channel) {
  if (bounds.width <= x || bounds.height <= y || bounds.bound.empty()) return 0.0;
  return bounds.at(x, y)[channel];
}

void compare_vertex_outputs(const runner::FrameResult& port, const runner::FrameResult& original,
                            PortVsOriginal& out) {
  for (const auto& varying : original.varyings) {
    const runner::CapturedVarying* other = port.varying(varying.name);
    if (other == nullptr || other->values.size() != varying.values.size()) {
      out.vertex_max_abs = std::numeric_limits<double>::infinity();  // a capture the port lost
      continue;
    }
    for (std::size_t i = 0; i < varying.values.size(); ++i) {
      const double d =
          std::fabs(static_cast<double>(other->values[i]) - static_cast<double>(varying.values[i]));
      out.vertex_max_abs =
          std::max(out.vertex_max_abs, std::isnan(d) ? std::numeric_limits<double>::infinity() : d);
    }
    out.vertex_values_compared += varying.values.size();
  }
}

}  // namespace

PortVsOriginal compare_with_original(const runner::FrameResult& port,
                                     const runner::FrameResult& original,
                                     const reference::ToleranceImage& port_bounds,
                                     const reference::ToleranceImage& original_bounds) {
  PortVsOriginal out;
  const std::size_t pixels =
      static_cast<std::size_t>(original.width) * static_cast<std::size_t>(original.height);
  if (port.width != original.width || port.height != original.height ||
      port.rgba.size() != pixels * 4 || original.rgba.size() != pixels * 4) {
    out.coverage_mismatches = std::max<std::size_t>(pixels, 1);
    return out;
  }
  double worst_excess = -1.0;
  for (int y = 0; y < original.height; ++y) {
    for (int x = 0; x < original.width; ++x) {
      const std::size_t at =
          (static_cast<std::size_t>(y) * static_cast<std::size_t>(original.width) +
           static_cast<std::size_t>(x)) *
          4;
      const float* p = port.rgba.data() + at;
      const float* o = original.rgba.data() + at;
      if (covered(p) != covered(o)) {
        ++out.coverage_mismatches;
        continue;
      }
      if (!covered(p)) continue;
      ++out.pixels_compared;
      bool over = false;
      for (int c = 0; c < 4; ++c) {
        const double bound =
            std::max(bound_at(port_bounds, x, y, c), bound_at(original_bounds, x, y, c));
        const double raw = std::fabs(static_cast<double>(p[c]) - static_cast<double>(o[c]));
        const double d = std::isnan(raw) ? std::numeric_limits<double>::infinity() : raw;
        const auto ch = static_cast<std::size_t>(c);
        out.max_abs_rgba[ch] = std::max(out.max_abs_rgba[ch], d);
        out.max_bound[ch] = std::max(out.max_bound[ch], bound);
        if (c < 3) out.max_8bit_steps = std::max(out.max_8bit_steps, d * 255.0);
        if (!(d <= bound) || !std::isfinite(bound))
          over = true;  // an unbounded pixel is never within
        // The worst pixel is the one furthest beyond its bound, or nearest to it while none is.
        const double excess =
            bound > 0.0 ? d / bound : (d > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
        if (excess > worst_excess) {
          worst_excess = excess;
          out.worst = {x, y, c, static_cast<double>(p[c]), static_cast<double>(o[c]), bound};
        }
      }
      if (over) ++out.beyond_bound;
    }
  }
  compare_vertex_outputs(port, original, out);
  return out;
}

std::string describe_mismatch(const PortVsOriginal& f, std::string_view target) {
  if (f.coverage_mismatches > 0) {
    return fmt::format(
        "the {} port and the original cover different pixels: {} are covered in one image but not "
        "the other.",
        target, f.coverage_mismatches);
  }
  if (f.beyond_bound > 0) {
    const auto& w = f.worst;
    return fmt::format(
        "the {} port differs from the original beyond the derived bound at {} of {} pixels; the "
        "worst, "
        "at ({}, {}), has {} {:.6f} where the original has {:.6f} (bound {:.2e}).",
        target, f.beyond_bound, f.pixels_compared, w.x, w.y, kChannels[w.channel], w.observed,
        w.exact, w.bound);
  }
  return "";
}

}  // namespace shadecheck::check
