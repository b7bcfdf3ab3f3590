// Textures from PNG files, read with libpng into the RGBA8 image GL is given. libpng does the
// decoding; this file bounds what it may be asked to decode and says why a file cannot be used.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>

#include "scene/scene.h"

namespace shadecheck::scene {

inline constexpr std::uintmax_t kMaxTextureFileBytes = std::uintmax_t{64} << 20;

// The image, its rows bottom to top: with flip_y (WebGL's UNPACK_FLIP_Y_WEBGL, which the book's
// texture samples set) the file's bottom row is t = 0; without it the file's top row is. Or why
// the file cannot be used: missing, not a regular file, over 64 MiB, not a PNG libpng reads, or
// wider or taller than kMaxTextureSide.
std::variant<TextureImage, std::string> read_png_texture(const std::filesystem::path& path,
                                                         bool flip_y);

// A checkerboard of `squares` squares along each side, colours a and b (8-bit RGBA), with a in
// the square at s = 0, t = 0; and a gradient from a at s = 0 to b at s = 1, each texel the
// mix at its centre, rounded to 8 bits.
TextureImage checkerboard_texture(int width, int height, int squares, const std::uint8_t (&a)[4],
                                  const std::uint8_t (&b)[4]);
TextureImage gradient_texture(int width, int height, const std::uint8_t (&a)[4],
                              const std::uint8_t (&b)[4]);

}  // namespace shadecheck::scene
