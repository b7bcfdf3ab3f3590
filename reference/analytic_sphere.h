// The exact picture of the true sphere: what the tessellated sphere approximates. The reference
// in evaluate.h lights the very mesh the backend draws, so it cannot see tessellation error; this
// one has no mesh at all, so measuring a frame against it counts everything that makes the
// frame differ from a sphere (flat facets, interpolated normals, a polygonal silhouette) as well
// as the arithmetic.
//
// Per pixel: the eye ray through the pixel centre (x + 0.5, y + 0.5), from the near plane to the
// far plane, is taken into object space with the inverse of the host's model-view-projection
// matrix and intersected with the unit sphere (scene::make_sphere's radius) in double; the
// nearest hit is lit per fragment (Listing 8.5) at its exact position with its exact normal
// (the position itself, through the normal matrix when the scene uses one). No depth buffer,
// no snapping: coverage is "the ray meets the sphere", which the mesh, being inscribed, never
// quite reaches at the silhouette.
#pragma once

#include "reference/evaluate.h"
#include "scene/scene.h"

namespace shadecheck::reference {

// The scene's lighting and camera, its geometry taken to be the unit sphere whatever its
// divisions; the image is width x height (not the scene's canvas, so one scene can be measured
// at several sizes). Pixels hold double colours (no framebuffer rounding: this is the exact
// answer), the clear colour where the ray misses; `triangle` is -1 everywhere and `triangles`
// is empty. Rows bottom-up, like every ReferenceImage.
ReferenceImage analytic_sphere(const scene::Scene& scene, const HostMatrices& host, int width,
                               int height);

}  // namespace shadecheck::reference
