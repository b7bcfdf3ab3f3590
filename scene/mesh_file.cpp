#include "scene/mesh_file.h"

#include <cmath>
#include <system_error>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include "report/file_kind.h"

namespace shadecheck::scene {
namespace {

bool finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Assimp's steps for a drawable triangle list: every polygon triangulated, points and lines
// dropped, the nodes' transforms applied and the meshes merged into as few as they allow,
// identical vertices joined; normals computed where the scene asks for them.
unsigned int import_steps(MeshNormals normals) {
  unsigned int steps = aiProcess_Triangulate | aiProcess_SortByPType |
                       aiProcess_PreTransformVertices | aiProcess_JoinIdenticalVertices;
  if (normals == MeshNormals::Smooth)
    steps |= aiProcess_GenSmoothNormals | aiProcess_ForceGenNormals;
  if (normals == MeshNormals::Flat) steps |= aiProcess_GenNormals | aiProcess_ForceGenNormals;
  return steps;
}

}  // namespace

std::variant<Mesh, std::string> read_mesh_file(const std::filesystem::path& path,
                                               MeshNormals normals) {
  if (std::string problem = data_file_problem(path, kMaxMeshFileBytes, "a mesh file");
      !problem.empty())
    return problem;

  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* imported = importer.ReadFile(path.string(), import_steps(normals));
  if (imported == nullptr)
    return fmt::format("is not a mesh Assimp can read: {}", importer.GetErrorString());

  Mesh mesh;
  // Texture coordinates are kept only where every part has a first set: a mesh half of whose
  // vertices had none could not be textured.
  bool all_textured = true;
  for (unsigned int m = 0; m < imported->mNumMeshes; ++m) {
    const aiMesh& part = *imported->mMeshes[m];
    if ((part.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    if (part.mNormals == nullptr)
      return std::string(
          "has no vertex normals (set geometry.normals = \"smooth\" or \"flat\" to compute them)");
    const std::size_t base = mesh.positions.size();
    if (base + part.mNumVertices > kMaxMeshVertices)
      return fmt::format(
          "has more than {} vertices after triangulation, beyond what 16-bit indices reach",
          kMaxMeshVertices);
    for (unsigned int v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D& p = part.mVertices[v];
      const aiVector3D& n = part.mNormals[v];
      if (!finite(p) || !finite(n))
        return fmt::format("vertex {} has a position or normal that is not finite", base + v + 1);
      mesh.positions.emplace_back(p.x, p.y, p.z);
      mesh.normals.emplace_back(n.x, n.y, n.z);
      if (part.HasTextureCoords(0)) {
        const aiVector3D& st = part.mTextureCoords[0][v];
        if (!std::isfinite(st.x) || !std::isfinite(st.y))
          return fmt::format("vertex {} has a texture coordinate that is not finite", base + v + 1);
        mesh.tex_coords.emplace_back(st.x, st.y);
      }
    }
    all_textured = all_textured && part.HasTextureCoords(0);
    for (unsigned int f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices != 3) continue;  // what the triangulation left of a degenerate one
      for (unsigned int i = 0; i < 3; ++i)
        mesh.indices.push_back(static_cast<std::uint32_t>(base + face.mIndices[i]));
    }
  }
  if (mesh.indices.empty()) return std::string("has no triangles");
  if (!all_textured) mesh.tex_coords.clear();
  return mesh;
}

}  // namespace shadecheck::scene
