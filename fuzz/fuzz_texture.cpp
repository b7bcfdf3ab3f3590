// scene::read_png_texture on one input as a PNG file, with and without flip_y. libpng reads a
// path here as the scene reader does, so the input is written to a file in a folder of this
// process's own under /dev/shm. Whatever the bytes, the reader returns an image or a reason,
// never throws or aborts inside libpng, and an image it returns has the size it says it has
// and is within the largest side the runner draws.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include "fuzz/private_dir.h"
#include "scene/texture_file.h"

using namespace shadecheck;

namespace {

std::filesystem::path g_png;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_png = fuzz::make_private_dir("texture") / "fuzz.png";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(g_png, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  for (const bool flip_y : {true, false}) {
    const auto read = scene::read_png_texture(g_png, flip_y);
    if (const auto* reason = std::get_if<std::string>(&read)) {
      if (reason->empty()) std::abort();
      continue;
    }
    const auto& image = std::get<scene::TextureImage>(read);
    if (image.width < 1 || image.height < 1 || image.width > scene::kMaxTextureSide ||
        image.height > scene::kMaxTextureSide ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
      std::abort();
  }
  return 0;
}
