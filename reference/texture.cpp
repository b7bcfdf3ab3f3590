#include "reference/texture.h"

#include <optional>

namespace shadecheck::reference::texture_detail {

namespace {

// The texel indices along one axis that some coordinate within `error` (in texels) of u may
// select, first to last, with `footprint` texels from each (1 for nearest, 2 for linear at
// u - 1/2); nullopt where they cover the whole texture or more.
struct IndexRange {
  long long first = 0;
  long long last = 0;
};
std::optional<IndexRange> indices(double u, double error, int footprint, int size) {
  const double offset = footprint == 2 ? 0.5 : 0.0;
  const long long first = floor_index(u - offset - error);
  const long long last = floor_index(u - offset + error) + footprint - 1;
  if (!std::isfinite(u) || !std::isfinite(error) || last - first + 1 >= 2LL * size)
    return std::nullopt;
  return IndexRange{first, last};
}

}  // namespace

glm::dvec4 sample_spread(const scene::Texture& texture, double s, double es, double t, double et,
                         const glm::dvec4& value) {
  const int w = texture.image->width, h = texture.image->height;
  const double u = s * w, v = t * h;
  // The coordinate's error in texels, and the sampler's own.
  const double eu = es * w + std::fabs(u) * kCoordinateRelative + kSubTexel;
  const double ev = et * h + std::fabs(v) * kCoordinateRelative + kSubTexel;
  const int footprint = texture.filter == scene::TextureFilter::Linear ? 2 : 1;
  const auto across = indices(u, eu, footprint, w);
  const auto down = indices(v, ev, footprint, h);
  const IndexRange all_u{0, w - 1}, all_v{0, h - 1};
  const IndexRange ru = across.value_or(all_u), rv = down.value_or(all_v);
  glm::dvec4 low(1.0), high(0.0), step_u(0.0), step_v(0.0);
  for (long long j = rv.first; j <= rv.last; ++j) {
    for (long long i = ru.first; i <= ru.last; ++i) {
      const glm::dvec4 c = texel(texture, i, j);
      low = glm::min(low, c);
      high = glm::max(high, c);
      if (i < ru.last) step_u = glm::max(step_u, glm::abs(texel(texture, i + 1, j) - c));
      if (j < rv.last) step_v = glm::max(step_v, glm::abs(texel(texture, i, j + 1) - c));
    }
  }
  glm::dvec4 spread = glm::max(high - value, value - low);
  if (footprint == 2 && across && down) {
    const glm::dvec4 lipschitz = step_u * (eu + kSubTexel) + step_v * (ev + kSubTexel);
    spread = glm::min(spread, lipschitz);
  }
  return spread;
}

}  // namespace shadecheck::reference::texture_detail
