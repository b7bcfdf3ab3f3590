// scene::read_mesh_file on one input as a Wavefront OBJ file, with each of the three normal
// sources. Assimp reads a path, so the input is written to a file in a folder of this process's
// own under /dev/shm. Whatever the bytes, the reader returns a mesh or a reason, never throws,
// and a mesh it returns holds only finite values and indices inside it.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <variant>

#include "fuzz/private_dir.h"
#include "scene/mesh_file.h"

using namespace shadecheck;

namespace {

std::filesystem::path g_dir;
std::filesystem::path g_mesh;

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_dir = fuzz::make_private_dir("mesh");
  g_mesh = g_dir / "fuzz.obj";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(g_mesh, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  for (const auto normals :
       {scene::MeshNormals::File, scene::MeshNormals::Smooth, scene::MeshNormals::Flat}) {
    const auto read = scene::read_mesh_file(g_mesh, normals);
    const auto* mesh = std::get_if<scene::Mesh>(&read);
    if (mesh == nullptr) continue;
    if (mesh->positions.size() != mesh->normals.size() ||
        mesh->positions.size() > scene::kMaxMeshVertices || mesh->indices.size() % 3 != 0)
      std::abort();
    for (std::size_t i = 0; i < mesh->positions.size(); ++i)
      if (!finite(mesh->positions[i]) || !finite(mesh->normals[i])) std::abort();
    for (const std::uint32_t index : mesh->indices)
      if (index >= mesh->positions.size()) std::abort();
  }
  return 0;
}
