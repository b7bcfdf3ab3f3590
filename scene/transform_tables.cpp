// [model], [view], [projection] and [animation]: the matrices the host computes with cuon-matrix.
#include <array>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "scene/scene_tables.h"

namespace shadecheck::scene::detail {

namespace {

bool is_zero(const glm::dvec3& v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

constexpr std::array<std::string_view, 4> kStepKeys{"translate", "rotate", "axis", "scale"};

// One model step, like one Matrix4 call: { translate = [x, y, z] },
// { rotate = degrees, axis = [x, y, z] } or { scale = [x, y, z] }.
std::optional<Transform> read_step(TableReader& step, bool allow_singular) {
  const int operations =
      int{step.has("translate")} + int{step.has("rotate")} + int{step.has("scale")};
  if (operations != 1) {
    step.context().error(step.where(), "scene-invalid-value",
                         fmt::format("{}: expected exactly one of translate, rotate, scale, got {}",
                                     step.path(), operations));
    return std::nullopt;
  }
  Transform transform;
  if (step.has("rotate")) {
    transform.kind = Transform::Kind::Rotate;
    const auto angle = step.number("rotate", Need::Required);
    const auto axis = step.vec3("axis", Need::Required);
    if (axis && is_zero(*axis)) step.error("axis", "scene-zero-length", "must not be zero length");
    if (!angle || !axis || is_zero(*axis)) return std::nullopt;
    transform.angle_degrees = *angle;
    transform.vector = *axis;
    return transform;
  }
  step.inapplicable("axis", "only a rotate step has an axis");
  if (step.has("translate")) {
    transform.kind = Transform::Kind::Translate;
    const auto offset = step.vec3("translate", Need::Required);
    if (!offset) return std::nullopt;
    transform.vector = *offset;
    return transform;
  }
  transform.kind = Transform::Kind::Scale;
  const auto factors = step.vec3("scale", Need::Required);
  if (!factors) return std::nullopt;
  if (!allow_singular && (factors->x == 0.0 || factors->y == 0.0 || factors->z == 0.0)) {
    // A singular model matrix has no inverse transpose, so normals could not be transformed
    // (model.singular = true lets an extreme case ask for one anyway).
    step.error("scale", "scene-out-of-range", "factors must be non-zero");
    return std::nullopt;
  }
  transform.vector = *factors;
  return transform;
}

}  // namespace

void read_model(TableReader& table, Scene& scene) {
  if (const auto singular = table.boolean("singular", Need::Optional))
    scene.allow_singular_model = *singular;
  const toml::node* node = table.table().get("steps");
  if (!node) return;  // no steps: the identity, as in Listing 8.1
  const toml::array* steps = node->as_array();
  if (!steps) {
    table.error("steps", "scene-wrong-type",
                fmt::format("expected an array of tables, got {}", describe(node->type())));
    return;
  }
  for (std::size_t i = 0; i < steps->size(); ++i) {
    const toml::node& element = *steps->get(i);
    const std::string path = fmt::format("{}[{}]", table.path("steps"), i);
    const toml::table* step_table = element.as_table();
    if (!step_table) {
      table.context().error(
          location_of(element.source()), "scene-wrong-type",
          fmt::format("{}: expected a table, got {}", path, describe(element.type())));
      continue;
    }
    TableReader step(*step_table, path, kStepKeys, table.context());
    if (const auto transform = read_step(step, scene.allow_singular_model))
      scene.model_transforms.push_back(*transform);
  }
}

void read_view(TableReader& table, Scene& scene) {
  const auto eye = table.vec3("eye", Need::Required);
  const auto center = table.vec3("center", Need::Required);
  const auto up = table.vec3("up", Need::Required);
  if (eye) scene.camera.eye = *eye;
  if (center) scene.camera.center = *center;
  if (up) scene.camera.up = *up;
  // lookAt divides by the length of (center - eye) and of up x (center - eye).
  if (eye && center && *eye == *center) {
    table.error("center", "scene-degenerate-view",
                "must differ from view.eye (no viewing direction)");
  } else if (up && is_zero(*up)) {
    table.error("up", "scene-zero-length", "must not be zero length");
  } else if (eye && center && up) {
    const glm::dvec3 forward = glm::normalize(*center - *eye);
    if (glm::length(glm::cross(forward, glm::normalize(*up))) < 1e-9) {
      table.error("up", "scene-degenerate-view", "must not be parallel to the viewing direction");
    }
  }
}

void read_projection(TableReader& table, Scene& scene) {
  if (const auto fovy = table.number("fovy", Need::Required)) {
    if (*fovy > 0.0 && *fovy < 180.0)
      scene.camera.fovy_degrees = *fovy;
    else
      table.error("fovy", "scene-out-of-range",
                  fmt::format("must be in (0, 180) degrees, got {}", format_number(*fovy)));
  }
  const auto near = table.number("near", Need::Required);
  if (near) {
    if (*near > 0.0)
      scene.camera.near = *near;
    else
      table.error("near", "scene-out-of-range",
                  fmt::format("must be greater than 0, got {}", format_number(*near)));
  }
  if (const auto far = table.number("far", Need::Required)) {
    scene.camera.far = *far;
    if (near && *far <= *near) {
      table.error("far", "scene-out-of-range",
                  fmt::format("must be greater than projection.near ({}), got {}",
                              format_number(*near), format_number(*far)));
    }
  }
}

void read_animation(TableReader& table, Scene& scene) {
  Animation animation;
  bool complete = true;
  if (const auto axis = table.vec3("axis", Need::Required)) {
    if (is_zero(*axis)) table.error("axis", "scene-zero-length", "must not be zero length");
    animation.axis = *axis;
  } else {
    complete = false;
  }
  const auto speed = table.number("degrees_per_second", Need::Required);
  const auto angle = table.number("angle", Need::Required);
  if (!speed || !angle || !complete) return;
  animation.degrees_per_second = *speed;
  animation.angle_degrees = *angle;
  scene.animation = animation;
}

}  // namespace shadecheck::scene::detail
