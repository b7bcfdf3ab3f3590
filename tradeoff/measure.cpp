#include "tradeoff/measure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "check/compare.h"

namespace shadecheck::tradeoff {

namespace {

bool frame_covers(const runner::FrameResult& frame, std::size_t pixel) {
  return frame.rgba[4 * pixel + 3] != check::kCoverageSentinelAlpha;
}

}  // namespace

std::size_t covered_pixels(const runner::FrameResult& frame) {
  std::size_t n = 0;
  for (std::size_t i = 0; 4 * i + 3 < frame.rgba.size(); ++i) n += frame_covers(frame, i) ? 1 : 0;
  return n;
}

ErrorFigures frame_error(const runner::FrameResult& frame, const reference::ReferenceImage& exact) {
  ErrorFigures figures;
  if (frame.width != exact.width || frame.height != exact.height ||
      frame.rgba.size() !=
          4 * static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height)) {
    figures.max_abs = std::numeric_limits<double>::infinity();
    return figures;
  }
  std::vector<double> errors;
  errors.reserve(exact.pixels.size());
  double sum = 0.0;
  std::size_t over = 0;
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(frame.width) +
                            static_cast<std::size_t>(x);
      const auto& ref = exact.at(x, y);
      const bool drawn = frame_covers(frame, i);
      if (drawn != ref.covered) ++figures.coverage_mismatches;
      if (!drawn || !ref.covered) continue;
      double e = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double d = std::fabs(
            static_cast<double>(frame.rgba[4 * i + static_cast<std::size_t>(c)]) - ref.rgba[c]);
        e = std::isnan(d) ? std::numeric_limits<double>::infinity() : std::max(e, d);
      }
      errors.push_back(e);
      sum += e;
      figures.max_abs = std::max(figures.max_abs, e);
      // A hair under the step, so that an error of exactly one step, rounded in fp32, counts.
      over += e >= kOneStep * (1.0 - 1e-6) ? 1 : 0;
    }
  }
  figures.compared = errors.size();
  if (errors.empty()) return figures;
  figures.mean_abs = sum / static_cast<double>(errors.size());
  figures.share_over_one_step = static_cast<double>(over) / static_cast<double>(errors.size());
  // Nearest rank: the smallest error that 99% of the pixels do not exceed.
  const std::size_t rank =
      static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(errors.size())));
  const auto nth = errors.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(rank, 1) - 1);
  std::nth_element(errors.begin(), nth, errors.end());
  figures.p99_abs = *nth;
  return figures;
}

double quantile(std::vector<double>& values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double at = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (values[hi] - values[lo]) * (at - static_cast<double>(lo));
}

TimingFigures frame_timing(const runner::FrameResult& frame) {
  TimingFigures t;
  t.first_frame_ms = frame.first_frame_ms;
  // The first frame compiles the shader variant (llvmpipe's JIT): the warm-up. Every frame
  // after it is a sample, frame_ms included.
  std::vector<double> times = frame.frame_times_ms;
  times.push_back(frame.frame_ms);
  t.frames = times.size();
  t.median_ms = quantile(times, 0.5);
  t.spread_ms = quantile(times, 0.75) - quantile(times, 0.25);
  t.min_ms = quantile(times, 0.0);
  std::vector<double> cpu = frame.frame_cpu_times_ms;
  t.cpu_median_ms = quantile(cpu, 0.5);
  t.cpu_spread_ms = quantile(cpu, 0.75) - quantile(cpu, 0.25);
  return t;
}

}  // namespace shadecheck::tradeoff
