// The matrices the chapter's JavaScript computes with cuon-matrix.js, in double.
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

namespace shadecheck::scene {

glm::dmat4 model_matrix(const Scene& scene) {
  // Matrix4's setTranslate/rotate/scale post-multiply: setTranslate(T).rotate(R) is M = T * R,
  // so the last step applies to the vertex first.
  glm::dmat4 model(1.0);
  for (const Transform& step : scene.model_transforms) {
    switch (step.kind) {
      case Transform::Kind::Translate:
        model = glm::translate(model, step.vector);
        break;
      case Transform::Kind::Rotate:
        model = glm::rotate(model, glm::radians(step.angle_degrees), step.vector);
        break;
      case Transform::Kind::Scale:
        model = glm::scale(model, step.vector);
        break;
    }
  }
  if (scene.animation) {  // the samples' modelMatrix.setRotate(currentAngle, axis) at the checked
                          // angle
    model = glm::rotate(model, glm::radians(scene.animation->angle_degrees), scene.animation->axis);
  }
  return model;
}

glm::dmat4 view_matrix(const Scene& scene) {
  // Matrix4.lookAt is right-handed, like gluLookAt.
  return glm::lookAtRH(scene.camera.eye, scene.camera.center, scene.camera.up);
}

glm::dmat4 projection_matrix(const Scene& scene) {
  // Matrix4.setPerspective(fovy, canvas.width/canvas.height, near, far): right-handed, GL depth
  // -1..1.
  const double aspect = static_cast<double>(scene.width) / static_cast<double>(scene.height);
  return glm::perspectiveRH_NO(glm::radians(scene.camera.fovy_degrees), aspect, scene.camera.near,
                               scene.camera.far);
}

double cosine_of_degrees(double degrees) { return std::cos(glm::radians(degrees)); }

glm::dvec3 uploaded_light_direction(const Light& light) {
  // Listing 8.1 lines 72-73: Vector3.normalize() before gl.uniform3fv.
  const glm::dvec3& d = light.direction;
  if (!light.normalize_direction) return d;
  const double length_squared = glm::dot(d, d);
  if (std::isfinite(length_squared) && length_squared >= std::numeric_limits<double>::min())
    return glm::normalize(d);
  // A huge direction's length squared overflows (1e308 squared is inf) and a tiny one's
  // underflows, though the direction itself is finite and has a unit vector: scaled by its
  // largest component first, its length is between 1 and 2. Zero and non-finite directions
  // keep what normalize makes of them.
  const double largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (!(largest > 0.0) || !std::isfinite(largest)) return glm::normalize(d);
  return glm::normalize(d / largest);
}

}  // namespace shadecheck::scene
