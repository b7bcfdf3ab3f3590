// texture2D(sampler, st) for a scene's texture, over every number type of the reference.
//
// GL ES 2.0 section 3.7.7 (and 3.00's 3.8.10) on a one-level 2D texture of W x H texels:
// u = s W, v = t H; GL_NEAREST takes the texel (floor u, floor v), GL_LINEAR the four around
// (u - 1/2, v - 1/2) weighted by their fractions; each index then wrapped by the axis's mode
// (clamp to the edge, repeat, or mirrored repeat). An 8-bit channel c reads as c / 255.
//
// The models (double, float, Half) take the texel GL's rules give at the coordinate the model
// computed, and read it in their own type. The bound (BoundedValue) allows, on top of the
// coordinate's own error:
//  * the sampler's arithmetic: u carries a relative 2^-22 of itself and 2^-8 of a texel (eight
//    bits of sub-texel precision, which llvmpipe and softpipe both meet);
//  * for GL_NEAREST, every texel that some u and v within those errors select: the bound is the
//    distance from the chosen texel to the farthest of them, per channel;
//  * for GL_LINEAR, the smaller of the same over the texels any of the footprints touch (any
//    weights in [0, 1] give a value within their range, whatever the weights' precision) and a
//    Lipschitz bound: the largest difference of neighbouring touched texels times the
//    coordinate's error plus 2^-8 per axis for the weights' precision;
//  * the result's precision: a fragment shader's sampler is lowp unless declared otherwise
//    (GLSL ES 1.00 section 4.5.3), absolute 2^-8, so 2^-9 for the rounding to it.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <glm/glm.hpp>

#include "reference/bounded.h"
#include "reference/vector.h"
#include "scene/scene.h"

namespace shadecheck::reference {

namespace texture_detail {

inline int wrap(long long i, int size, scene::TextureWrap mode) {
  const long long n = size;
  switch (mode) {
    case scene::TextureWrap::ClampToEdge:
      return static_cast<int>(std::clamp(i, 0LL, n - 1));
    case scene::TextureWrap::Repeat:
      return static_cast<int>(((i % n) + n) % n);
    case scene::TextureWrap::MirroredRepeat: {
      const long long m = ((i % (2 * n)) + 2 * n) % (2 * n);
      return static_cast<int>(m < n ? m : 2 * n - 1 - m);
    }
  }
  return 0;
}

inline glm::dvec4 texel(const scene::Texture& texture, long long i, long long j) {
  const scene::TextureImage& image = *texture.image;
  const std::size_t at = (static_cast<std::size_t>(wrap(j, image.height, texture.wrap_t)) *
                              static_cast<std::size_t>(image.width) +
                          static_cast<std::size_t>(wrap(i, image.width, texture.wrap_s))) *
                         4;
  const std::uint8_t* c = image.rgba.data() + at;
  return glm::dvec4(c[0], c[1], c[2], c[3]) / 255.0;
}

// A coordinate as a texel index, kept finite: far past any texture's size, a wrapped index
// repeats, so the clamp changes no texel that repeat or mirror select.
inline long long floor_index(double u) {
  constexpr double kFar = 0x1p52;
  if (std::isnan(u)) return 0;  // GL leaves the texel undefined; the bound allows any
  return static_cast<long long>(std::floor(std::clamp(u, -kFar, kFar)));
}

// The exact value GL's rules give at (s, t).
inline glm::dvec4 sample(const scene::Texture& texture, double s, double t) {
  const double u = s * texture.image->width, v = t * texture.image->height;
  if (texture.filter == scene::TextureFilter::Nearest)
    return texel(texture, floor_index(u), floor_index(v));
  const double a = u - 0.5, b = v - 0.5;
  const long long i = floor_index(a), j = floor_index(b);
  const double alpha = a - std::floor(a), beta = b - std::floor(b);
  const glm::dvec4 bottom = texel(texture, i, j) * (1.0 - alpha) + texel(texture, i + 1, j) * alpha;
  const glm::dvec4 top =
      texel(texture, i, j + 1) * (1.0 - alpha) + texel(texture, i + 1, j + 1) * alpha;
  return bottom * (1.0 - beta) + top * beta;
}

inline constexpr double kSubTexel = 0x1p-8;
inline constexpr double kCoordinateRelative = 0x1p-22;
inline constexpr double kLowpRounding = 0x1p-9;

// Per channel, how far the value at any coordinate within the errors can be from `value`.
glm::dvec4 sample_spread(const scene::Texture& texture, double s, double es, double t, double et,
                         const glm::dvec4& value);

}  // namespace texture_detail

template <class T>
requires std::is_same_v<T, double> || std::is_same_v<T, float> || std::is_same_v<T, Half> Vec4<T>
texture_sample(const scene::Texture& texture, const Vec2<T>& st) {
  const glm::dvec4 c = texture_detail::sample(texture, as_double(st.x), as_double(st.y));
  return {to<T>(c.x), to<T>(c.y), to<T>(c.z), to<T>(c.w)};
}

inline Vec4<BoundedValue> texture_sample(const scene::Texture& texture,
                                         const Vec2<BoundedValue>& st) {
  const double s = st.x.value(), t = st.y.value();
  const glm::dvec4 value = texture_detail::sample(texture, s, t);
  const ArithmeticBounds* a = st.x.arithmetic() != nullptr ? st.x.arithmetic() : st.y.arithmetic();
  glm::dvec4 spread(0.0);
  if (a != nullptr || st.x.error() > 0.0 || st.y.error() > 0.0) {
    spread = texture_detail::sample_spread(texture, s, st.x.error(), t, st.y.error(), value);
    spread += glm::dvec4(texture_detail::kLowpRounding);
  }
  if (!std::isfinite(s) || !std::isfinite(t)) spread = glm::dvec4(1.0);  // any texel at all
  return {BoundedValue(value.x, spread.x, a), BoundedValue(value.y, spread.y, a),
          BoundedValue(value.z, spread.z, a), BoundedValue(value.w, spread.w, a)};
}

// The number types texture_sample takes; the batches' lanes do not, and FrameReference runs
// textured programs one fragment at a time.
template <class T>
concept SamplesTextures = requires(const scene::Texture& texture, const Vec2<T>& st) {
  texture_sample(texture, st);
};

}  // namespace shadecheck::reference
