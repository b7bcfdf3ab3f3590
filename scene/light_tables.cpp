// [light] and [ambient]: the light sources of "Types of Light Source".
#include <array>

#include <fmt/format.h>

#include "scene/scene_tables.h"

namespace shadecheck::scene::detail {

namespace {

bool is_zero(const glm::dvec3& v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

void read_directional(TableReader& table, Light& light) {
  light.kind = LightKind::Directional;
  table.inapplicable("position", "a directional light has no position (use light.direction)");
  if (!table.has("direction")) {
    table.missing("direction", "a directional light needs a direction");
  } else if (const auto direction = table.vec3("direction", Need::Required)) {
    // Equation 8.4 takes a unit vector; a zero vector has no direction to normalise to.
    if (is_zero(*direction))
      table.error("direction", "scene-zero-length", "must not be zero length");
    light.direction = *direction;
  }
  if (const auto normalize = table.boolean("normalize", Need::Optional)) {
    light.normalize_direction = *normalize;
  }
}

void read_point(TableReader& table, Light& light) {
  light.kind = LightKind::Point;
  table.inapplicable("direction", "a point light has no fixed direction (use light.position)");
  table.inapplicable("normalize", "only a directional light's direction is normalised by the host");
  if (!table.has("position")) {
    table.missing("position", "a point light needs a position");
  } else if (const auto position = table.vec3("position", Need::Required)) {
    light.position = *position;
  }
}

}  // namespace

void read_light(TableReader& table, Scene& scene) {
  if (const auto color = table.vec3("color", Need::Required)) {
    check_color(table, "color", std::array{color->r, color->g, color->b});
    scene.light.color = *color;
  }
  static constexpr std::array<std::string_view, 2> kKinds{"directional", "point"};
  const auto kind = table.choice("kind", Need::Required, kKinds);
  if (!kind) return;  // which keys apply depends on the kind
  if (*kind == 0)
    read_directional(table, scene.light);
  else
    read_point(table, scene.light);
}

void read_ambient(TableReader& table, Scene& scene) {
  if (const auto color = table.vec3("color", Need::Required)) {
    check_color(table, "color", std::array{color->r, color->g, color->b});
    scene.light.ambient = *color;
  }
}

}  // namespace shadecheck::scene::detail
