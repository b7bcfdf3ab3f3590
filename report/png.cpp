#include "report/png.h"

#include <algorithm>
#include <cmath>
#include <csetjmp>

#include <png.h>

#include "report/atomic_file.h"

namespace shadecheck {

namespace {

std::uint8_t to8(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

void put(Rgba8Image& img, int x, int row, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const auto i = (static_cast<std::size_t>(row) * static_cast<std::size_t>(img.width) +
                  static_cast<std::size_t>(x)) *
                 4;
  img.pixels[i] = r;
  img.pixels[i + 1] = g;
  img.pixels[i + 2] = b;
  img.pixels[i + 3] = 255;
}

// Black -> red -> yellow -> white over t in [0, 1].
void ramp(double t, std::uint8_t& r, std::uint8_t& g, std::uint8_t& b) {
  t = std::clamp(t, 0.0, 1.0);
  r = to8(t * 3.0);
  g = to8(t * 3.0 - 1.0);
  b = to8(t * 3.0 - 2.0);
}

Rgba8Image blank(int width, int height) {
  Rgba8Image img;
  img.width = width;
  img.height = height;
  img.pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  return img;
}

}  // namespace

Rgba8Image to_display(const std::vector<float>& rgba, int width, int height) {
  Rgba8Image img = blank(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const auto i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)) *
                     4;
      const int row = height - 1 - y;
      if (std::isnan(rgba[i]) || std::isnan(rgba[i + 1]) || std::isnan(rgba[i + 2])) {
        put(img, x, row, 0, 255, 255);
      } else {
        put(img, x, row, to8(rgba[i]), to8(rgba[i + 1]), to8(rgba[i + 2]));
      }
    }
  }
  return img;
}

Rgba8Image heatmap(const std::vector<float>& error, int width, int height, double scale) {
  Rgba8Image img = blank(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float e = error[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(x)];
      const int row = height - 1 - y;
      if (std::isnan(e)) {
        put(img, x, row, 0, 255, 255);
        continue;
      }
      if (std::isinf(e)) {
        put(img, x, row, 255, 0, 255);
        continue;
      }
      std::uint8_t r, g, b;
      ramp(scale > 0 ? e / scale : 0.0, r, g, b);
      put(img, x, row, r, g, b);
    }
  }
  return img;
}

Rgba8Image heatmap_legend(int width, int height) {
  Rgba8Image img = blank(width, height);
  for (int x = 0; x < width; ++x) {
    std::uint8_t r, g, b;
    ramp(static_cast<double>(x) / std::max(1, width - 1), r, g, b);
    for (int row = 0; row < height; ++row) put(img, x, row, r, g, b);
  }
  return img;
}

std::string encode_png(const Rgba8Image& image) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_write_struct(&png, &info);
    return {};
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return {};
  }
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep data, png_size_t n) {
        static_cast<std::string*>(png_get_io_ptr(p))
            ->append(reinterpret_cast<const char*>(data), n);
      },
      nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = 0; row < image.height; ++row) {
    auto* data =
        const_cast<png_bytep>(image.pixels.data() + static_cast<std::size_t>(row) *
                                                        static_cast<std::size_t>(image.width) * 4);
    png_write_row(png, data);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

bool write_png(const std::filesystem::path& path, const Rgba8Image& image, Diagnostics& diags) {
  const std::string bytes = encode_png(image);
  if (bytes.empty()) {
    diags.error(path.string(), 0, 0, "output", "could not encode the PNG image");
    return false;
  }
  return write_file_atomically(path, bytes, diags);
}

}  // namespace shadecheck
