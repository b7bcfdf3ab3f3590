// Meshes from files: a Wavefront OBJ (or any format Assimp reads) becomes the harness mesh a
// scene draws, triangulated, with its vertex normals. Assimp does the parsing; this file says
// what the check needs of the result and refuses, with a reason, what it cannot draw.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>

#include "scene/mesh.h"

namespace shadecheck::scene {

// Where the vertex normals come from: the file's own, or computed by Assimp from the triangles
// (smooth: averaged at shared vertices; flat: one per face, the vertices split).
enum class MeshNormals { File, Smooth, Flat };

// A WebGL 1 program draws with 16-bit indices unless it enables OES_element_index_uint, so a
// mesh may have at most 65,536 vertices after the triangulation and the merge of identical
// vertices; the file itself at most 64 MiB, measured before it is read.
inline constexpr std::size_t kMaxMeshVertices = 65536;
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{64} << 20;

// The mesh, or why it cannot be drawn ("has no vertex normals (set normals = \"smooth\" ...)").
// Colours are left empty: the scene's base colour fills them. Texture coordinates are the file's
// first set, or empty where it has none.
std::variant<Mesh, std::string> read_mesh_file(const std::filesystem::path& path,
                                               MeshNormals normals);

}  // namespace shadecheck::scene
