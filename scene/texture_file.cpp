#include "scene/texture_file.h"

#include <cmath>
#include <cstring>
#include <system_error>

#include <fmt/format.h>
#include <png.h>

#include "report/file_kind.h"

namespace shadecheck::scene {

std::variant<TextureImage, std::string> read_png_texture(const std::filesystem::path& path,
                                                         bool flip_y) {
  if (std::string problem = data_file_problem(path, kMaxTextureFileBytes, "a texture file");
      !problem.empty())
    return problem;

  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0)
    return fmt::format("is not a PNG libpng can read: {}", png.message);
  // The size is known from the header: refuse before allocating for the pixels.
  if (png.width < 1 || png.height < 1 || png.width > static_cast<png_uint_32>(kMaxTextureSide) ||
      png.height > static_cast<png_uint_32>(kMaxTextureSide)) {
    const std::string why = fmt::format("is {}x{} texels, beyond the limit of {} a side", png.width,
                                        png.height, kMaxTextureSide);
    png_image_free(&png);
    return why;
  }
  png.format = PNG_FORMAT_RGBA;
  TextureImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  // A negative stride stores the file's first (top) row last, so that row 0 is its bottom one.
  const auto stride = static_cast<png_int_32>(PNG_IMAGE_ROW_STRIDE(png));
  if (png_image_finish_read(&png, nullptr, image.rgba.data(), flip_y ? -stride : stride, nullptr) ==
      0) {
    const std::string why = fmt::format("is not a PNG libpng can read: {}", png.message);
    png_image_free(&png);
    return why;
  }
  return image;
}

TextureImage checkerboard_texture(int width, int height, int squares, const std::uint8_t (&a)[4],
                                  const std::uint8_t (&b)[4]) {
  TextureImage image{width, height, {}};
  image.rgba.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const bool first = ((i * squares / width) + (j * squares / height)) % 2 == 0;
      const std::uint8_t* colour = first ? a : b;
      image.rgba.insert(image.rgba.end(), colour, colour + 4);
    }
  }
  return image;
}

TextureImage gradient_texture(int width, int height, const std::uint8_t (&a)[4],
                              const std::uint8_t (&b)[4]) {
  TextureImage image{width, height, {}};
  image.rgba.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const double s = (i + 0.5) / width;
      for (int c = 0; c < 4; ++c)
        image.rgba.push_back(static_cast<std::uint8_t>(std::lround((1.0 - s) * a[c] + s * b[c])));
    }
  }
  return image;
}

}  // namespace shadecheck::scene
