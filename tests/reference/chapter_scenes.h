// The chapter's scenes built by hand (values from the listings, or from the published samples
// where FACTS says the chapter is silent), with the host matrices computed directly with glm so
// these tests do not depend on scene/scene.cpp.
#pragma once

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/glm.hpp>

#include "reference/evaluate.h"
#include "scene/mesh.h"
#include "scene/scene.h"

namespace shadecheck::reference::testing {

struct ChapterScene {
  scene::Scene scene;
  scene::Mesh mesh;
  HostMatrices host;
};

inline HostMatrices camera(const glm::dvec3& eye, const glm::dmat4& model = glm::dmat4(1.0)) {
  HostMatrices h;
  h.model = model;
  h.view = glm::lookAt(eye, glm::dvec3(0.0), glm::dvec3(0.0, 1.0, 0.0));
  h.projection = glm::perspective(glm::radians(30.0), 1.0, 1.0, 100.0);
  return h;
}

// Listing 8.1: red cube of half-size 1, white directional light normalize(0.5, 3, 4),
// perspective(30, 1, 1, 100), lookAt(3, 3, 7, 0, 0, 0, 0, 1, 0), 400 x 400.
inline ChapterScene lighted_cube(bool ambient = false) {
  ChapterScene c;
  c.scene.name = ambient ? "LightedCube_ambient" : "LightedCube";
  c.scene.lights.front().kind = scene::LightKind::Directional;
  c.scene.lights.front().color = glm::dvec3(1.0);
  c.scene.lights.front().direction = glm::dvec3(0.5, 3.0, 4.0);
  if (ambient) c.scene.ambient = glm::dvec3(0.2);
  c.scene.camera.eye = glm::dvec3(3.0, 3.0, 7.0);
  c.mesh = scene::make_cube(1.0f, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  c.host = camera(c.scene.camera.eye);
  c.host.light_directions = {glm::normalize(c.scene.lights.front().direction)};
  return c;
}

// PointLightedSphere(_perFragment): white unit sphere, SPHERE_DIV 13, light (0.8, 0.8, 0.8) at
// (5, 8, 7), ambient 0.2, identity model, lookAt(0, 0, 6, ...), normal matrix.
inline ChapterScene point_lighted_sphere(bool per_fragment) {
  ChapterScene c;
  c.scene.name = per_fragment ? "PointLightedSphere_perFragment" : "PointLightedSphere";
  c.scene.geometry.shape = scene::Shape::Sphere;
  c.scene.base_color = glm::dvec4(1.0);
  c.scene.base_color_source = scene::BaseColorSource::Shader;
  c.scene.lights.front().kind = scene::LightKind::Point;
  c.scene.lights.front().color = glm::dvec3(0.8);
  c.scene.lights.front().position = glm::dvec3(5.0, 8.0, 7.0);
  c.scene.ambient = glm::dvec3(0.2);
  c.scene.model.evaluation =
      per_fragment ? scene::Evaluation::PerFragment : scene::Evaluation::PerVertex;
  c.scene.model.uses_normal_matrix = true;
  c.scene.camera.eye = glm::dvec3(0.0, 0.0, 6.0);
  c.mesh = scene::make_sphere(13, glm::vec4(1.0f));
  c.host = camera(c.scene.camera.eye);
  return c;
}

// PointLightedCube_perFragment: red cube of half-size 2 rotated 90 degrees about y, white point
// light at (2.3, 4.0, 3.5) (the samples' value), ambient 0.2, lookAt(6, 6, 14, ...).
inline ChapterScene point_lighted_cube(bool per_fragment) {
  ChapterScene c;
  c.scene.name = per_fragment ? "PointLightedCube_perFragment" : "PointLightedCube";
  c.scene.geometry.half_size = 2.0;
  c.scene.lights.front().kind = scene::LightKind::Point;
  c.scene.lights.front().color = glm::dvec3(1.0);
  c.scene.lights.front().position = glm::dvec3(2.3, 4.0, 3.5);
  c.scene.ambient = glm::dvec3(0.2);
  c.scene.model.evaluation =
      per_fragment ? scene::Evaluation::PerFragment : scene::Evaluation::PerVertex;
  c.scene.model.uses_normal_matrix = true;
  c.scene.camera.eye = glm::dvec3(6.0, 6.0, 14.0);
  c.mesh = scene::make_cube(2.0f, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  c.host = camera(c.scene.camera.eye,
                  glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(0.0, 1.0, 0.0)));
  return c;
}

// The window position (GL, y up) of a world point, for locating faces in an image.
inline glm::dvec2 window_of(const ChapterScene& c, const glm::dvec3& world) {
  const glm::dvec4 clip = c.host.projection * c.host.view * glm::dvec4(world, 1.0);
  return {(clip.x / clip.w + 1.0) * 0.5 * c.scene.width,
          (clip.y / clip.w + 1.0) * 0.5 * c.scene.height};
}

}  // namespace shadecheck::reference::testing
