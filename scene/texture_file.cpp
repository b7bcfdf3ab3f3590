#include "scene/texture_file.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

#include <fmt/format.h>
#include <png.h>

#include "report/file_kind.h"

namespace shadecheck::scene {
namespace {

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

// Why the file's chunk structure is not one libpng should be given, or nothing. libpng allocates
// a chunk's declared length before it reads the chunk (a 47-byte file declaring a 2 GB sPLT
// chunk costs 2 GB), so every chunk up to IEND must fit in the file as it is. PNG's own limit on
// a chunk's length is 2^31 - 1 bytes.
std::string chunk_problem(const std::string& bytes) {
  static constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 8 || bytes.compare(0, 8, kSignature, 8) != 0)
    return "is not a PNG libpng can read: its first eight bytes are not the PNG signature";
  std::size_t at = 8;
  while (at + 12 <= bytes.size()) {
    const std::uint32_t length = big_endian(bytes, at);
    std::string type = bytes.substr(at + 4, 4);
    for (char& c : type)
      if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';
    if (length > 0x7fffffffu || length > bytes.size() - at - 12)
      return fmt::format(
          "is not a PNG libpng can read: its {} chunk at byte {} declares {} bytes, "
          "more than the file holds",
          type, at, length);
    at += 12 + std::size_t{length};
    if (type == "IEND") return {};
  }
  return "is not a PNG libpng can read: it ends before its IEND chunk";
}

}  // namespace

std::variant<TextureImage, std::string> read_png_texture(const std::filesystem::path& path,
                                                         bool flip_y) {
  if (std::string problem = data_file_problem(path, kMaxTextureFileBytes, "a texture file");
      !problem.empty())
    return problem;
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!in && !in.eof()) return "could not be read";
  }
  if (std::string problem = chunk_problem(bytes); !problem.empty()) return problem;

  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()) == 0)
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
