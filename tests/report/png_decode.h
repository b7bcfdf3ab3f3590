// Decoding PNG files with libpng for the tests, so that they judge an image by its pixels and not
// by its bytes.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <png.h>

namespace shadecheck::test {

// An 8-bit RGBA image, rows top to bottom (as report/png.h's Rgba8Image).
struct DecodedImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
};

// The image in `bytes`; width 0 when libpng cannot read it.
inline DecodedImage decode_png(const std::string& bytes) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  DecodedImage out;
  if (png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()) == 0) return out;
  image.format = PNG_FORMAT_RGBA;
  out.pixels.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, out.pixels.data(), 0, nullptr) == 0) {
    png_image_free(&image);
    out.pixels.clear();
    return out;
  }
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  return out;
}

// The pixel at column x and row `row` from the top.
inline std::array<int, 4> pixel_at(const DecodedImage& image, int x, int row) {
  const auto i = (static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
                  static_cast<std::size_t>(x)) *
                 4;
  return {image.pixels[i], image.pixels[i + 1], image.pixels[i + 2], image.pixels[i + 3]};
}

}  // namespace shadecheck::test
