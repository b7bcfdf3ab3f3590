#include "scene/mesh.h"

#include <cmath>
#include <numbers>

#include "scene/scene.h"

namespace shadecheck::scene {

Mesh make_cube(float half_size, glm::vec4 color) {
  // Listing 8.1's vertex order: front, right, up, left, down, back; four vertices a face.
  static const float kVertices[] = {
      1,  1,  1,  -1, 1,  1,  -1, -1, 1,  1,  -1, 1,   // v0-v1-v2-v3 front
      1,  1,  1,  1,  -1, 1,  1,  -1, -1, 1,  1,  -1,  // v0-v3-v4-v5 right
      1,  1,  1,  1,  1,  -1, -1, 1,  -1, -1, 1,  1,   // v0-v5-v6-v1 up
      -1, 1,  1,  -1, 1,  -1, -1, -1, -1, -1, -1, 1,   // v1-v6-v7-v2 left
      -1, -1, -1, 1,  -1, -1, 1,  -1, 1,  -1, -1, 1,   // v7-v4-v3-v2 down
      1,  -1, -1, -1, -1, -1, -1, 1,  -1, 1,  1,  -1,  // v4-v7-v6-v5 back
  };
  static const float kNormals[] = {
      0, 0,  1, 0, 0,  1, 0, 0,  1, 0, 0,  1, 1,  0, 0,  1,  0, 0,  1,  0, 0,  1,  0, 0,
      0, 1,  0, 0, 1,  0, 0, 1,  0, 0, 1,  0, -1, 0, 0,  -1, 0, 0,  -1, 0, 0,  -1, 0, 0,
      0, -1, 0, 0, -1, 0, 0, -1, 0, 0, -1, 0, 0,  0, -1, 0,  0, -1, 0,  0, -1, 0,  0, -1,
  };
  Mesh mesh;
  for (int v = 0; v < 24; ++v) {
    mesh.positions.emplace_back(kVertices[3 * v] * half_size, kVertices[3 * v + 1] * half_size,
                                kVertices[3 * v + 2] * half_size);
    mesh.normals.emplace_back(kNormals[3 * v], kNormals[3 * v + 1], kNormals[3 * v + 2]);
    mesh.colors.push_back(color);
    // Each face's four corners in Listing 8.1's order, as a textured cube maps them: the
    // first corner at (1, 1), then round the face to (0, 1), (0, 0) and (1, 0).
    static const glm::vec2 kCorners[] = {{1, 1}, {0, 1}, {0, 0}, {1, 0}};
    mesh.tex_coords.push_back(kCorners[v % 4]);
  }
  for (std::uint16_t face = 0; face < 6; ++face) {
    const auto base = static_cast<std::uint16_t>(face * 4);
    for (int i : {0, 1, 2, 0, 2, 3}) mesh.indices.push_back(static_cast<std::uint32_t>(base + i));
  }
  return mesh;
}

Mesh make_sphere(int divisions, glm::vec4 color) {
  Mesh mesh;
  const double pi = std::numbers::pi;
  for (int j = 0; j <= divisions; ++j) {
    const double aj = j * pi / divisions;
    for (int i = 0; i <= divisions; ++i) {
      const double ai = i * 2.0 * pi / divisions;
      const glm::vec3 p(static_cast<float>(std::sin(ai) * std::sin(aj)),
                        static_cast<float>(std::cos(aj)),
                        static_cast<float>(std::cos(ai) * std::sin(aj)));
      mesh.positions.push_back(p);
      mesh.normals.push_back(p);
      mesh.colors.push_back(color);
      // Longitude gives s and latitude t, with t = 1 at the top pole (j = 0).
      mesh.tex_coords.emplace_back(static_cast<float>(i) / static_cast<float>(divisions),
                                   1.0F - static_cast<float>(j) / static_cast<float>(divisions));
    }
  }
  for (int j = 0; j < divisions; ++j) {
    for (int i = 0; i < divisions; ++i) {
      const int p1 = j * (divisions + 1) + i;
      const int p2 = p1 + divisions + 1;
      for (int v : {p1, p2, p1 + 1, p1 + 1, p2, p2 + 1})
        mesh.indices.push_back(static_cast<std::uint32_t>(v));
    }
  }
  return mesh;
}

void apply_mesh_options(const Scene& scene, Mesh& mesh) {
  const double k = scene.mesh.normal_scale;
  if (k == 1.0 && !scene.mesh.normalize_normals) return;
  for (glm::vec3& n : mesh.normals) {
    glm::dvec3 v = glm::dvec3(n) * k;  // 1e-40 and 1e30 are ordinary doubles
    const double length = glm::length(v);
    if (scene.mesh.normalize_normals && length > 0.0) v /= length;
    n = glm::vec3(v);
  }
}

}  // namespace shadecheck::scene
