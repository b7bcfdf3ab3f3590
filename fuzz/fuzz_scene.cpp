// scene::read_scene on one input as a scene file. read_scene takes a path (shader paths are
// resolved against the scene's folder), so the input is written to a file in a folder of this
// process's own under /dev/shm, beside empty files named like every shader the seed scenes
// name, so that a scene can get past the shader-path checks to the tables after them.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "fuzz/fuzz_common.h"
#include "fuzz/private_dir.h"
#include "scene/scene_reader.h"

using namespace shadecheck;

namespace {

std::filesystem::path g_dir;
std::filesystem::path g_scene;

void touch(const std::filesystem::path& path) { std::ofstream(path, std::ios::binary).flush(); }

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_dir = fuzz::make_private_dir("scene");
  g_scene = g_dir / "fuzz.scene.toml";
  std::error_code ec;
  // The shader names the seed scenes use, so that they are found.
  for (const char* folder : {"shaders", "tests/check_cases"}) {
    const std::filesystem::path root = std::filesystem::path(SHADECHECK_SOURCE_DIR) / folder;
    for (std::filesystem::recursive_directory_iterator it(root, ec), end; !ec && it != end;
         it.increment(ec)) {
      const auto ext = it->path().extension();
      if (ext == ".vert" || ext == ".frag") touch(g_dir / it->path().filename());
    }
  }
  for (const char* name : {"a.vert", "a.frag", "fuzz.vert", "fuzz.frag"}) touch(g_dir / name);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(g_scene, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out)
      std::abort();  // /dev/shm full: not a finding, but nothing after this would mean anything
  }
  Diagnostics diags;
  const auto scene = scene::read_scene(g_scene, diags);  // documented never to throw
  (void)scene;
  fuzz::render_all(diags);
  return 0;
}
