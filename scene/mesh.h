// The fixed harness geometry: the chapter's cube (Listing 8.1) and the samples' sphere.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace shadecheck::scene {

struct Mesh {
  std::vector<glm::vec3> positions;  // object space, as uploaded (float, like Float32Array)
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> colors;       // per-vertex base colour (a_Color)
  std::vector<glm::vec2> tex_coords;   // (s, t), or empty where the mesh has none
  std::vector<std::uint32_t> indices;  // triangles (the runner draws them as 16-bit where they fit)
};

// 24 vertices (four per face, per-face normals) and 36 indices, as Listing 8.1 builds it,
// scaled by half_size (the point-light samples enlarge the cube to 2).
Mesh make_cube(float half_size, glm::vec4 color);

// Latitude-longitude unit sphere: (divisions+1)^2 vertices, normal = position,
// two triangles per quad as the book's PointLightedSphere builds it.
Mesh make_sphere(int divisions, glm::vec4 color);

// A scene's [mesh] options applied to the harness mesh it draws: each normal scaled by
// normal_scale in double and stored as float (so 1e-40 becomes an fp32 denormal, 1e30 stays
// finite), then, with normalize_normals, normalised in double as a careful host would. A no-op
// for the defaults.
struct Scene;
void apply_mesh_options(const Scene& scene, Mesh& mesh);

}  // namespace shadecheck::scene
