// [light] or [[lights]], and [ambient]: the light sources of "Types of Light Source", one or
// several.
#include <array>

#include <fmt/format.h>

#include "scene/scene_tables.h"

namespace shadecheck::scene::detail {

namespace {

bool is_zero(const glm::dvec3& v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

// A directional or spot light's direction, and whether the host normalises it; `missing` says
// why the light needs one.
void read_direction(TableReader& table, Light& light, std::string_view missing) {
  if (!table.has("direction")) {
    table.missing("direction", missing);
  } else if (const auto direction = table.vec3("direction", Need::Required)) {
    // Equation 8.4 takes a unit vector; a zero vector has no direction to normalise to.
    if (is_zero(*direction))
      table.error("direction", "scene-zero-length", "must not be zero length");
    light.direction = *direction;
  }
  if (const auto normalize = table.boolean("normalize", Need::Optional))
    light.normalize_direction = *normalize;
}

void read_directional(TableReader& table, Light& light) {
  light.kind = LightKind::Directional;
  table.inapplicable("position", "a directional light has no position (use direction)");
  table.inapplicable("attenuation", "a directional light is not attenuated by distance");
  read_direction(table, light, "a directional light needs a direction");
}

// 1 / (c + l d + q d^2): each coefficient at least 0 and one above it, so that the divisor is
// positive at every distance but, with c = 0, the light's own position.
void read_attenuation(TableReader& table, Light& light) {
  const auto coefficients = table.vec3("attenuation", Need::Optional);
  if (!coefficients) return;
  bool ok = false;
  for (int i = 0; i < 3; ++i) {
    const double k = (*coefficients)[i];
    if (!(k >= 0.0 && k <= 1e6)) {
      table.error("attenuation", "scene-out-of-range",
                  fmt::format("coefficient {} must be in 0..1e6, got {}", i, format_number(k)));
      return;
    }
    ok = ok || k > 0.0;
  }
  if (!ok) {
    table.error("attenuation", "scene-out-of-range",
                "at least one of the constant, linear and quadratic coefficients must be above 0");
    return;
  }
  light.attenuation = *coefficients;
}

void read_point(TableReader& table, Light& light) {
  light.kind = LightKind::Point;
  table.inapplicable("direction", "a point light has no fixed direction (use position)");
  table.inapplicable("normalize", "only a directional light's direction is normalised by the host");
  if (!table.has("position")) {
    table.missing("position", "a point light needs a position");
  } else if (const auto position = table.vec3("position", Need::Required)) {
    light.position = *position;
  }
  read_attenuation(table, light);
}

// A spot light: a point light whose light is confined to a cone about `direction`.
void read_spot(TableReader& table, Light& light) {
  light.kind = LightKind::Spot;
  if (!table.has("position"))
    table.missing("position", "a spot light needs a position");
  else if (const auto position = table.vec3("position", Need::Required))
    light.position = *position;
  read_direction(table, light, "a spot light needs the direction it points in");
  static constexpr std::array<std::string_view, 2> kEdges{"smooth", "hard"};
  if (const auto edge = table.choice("edge", Need::Optional, kEdges))
    light.smooth_edge = *edge == 0;
  const auto angle = [&](std::string_view key, Need need) -> std::optional<double> {
    const auto degrees = table.number(key, need);
    if (degrees && !(*degrees >= 0.0 && *degrees <= 90.0)) {
      table.error(key, "scene-out-of-range",
                  fmt::format("must be in 0..90 degrees, got {}", format_number(*degrees)));
      return std::nullopt;
    }
    return degrees;
  };
  const auto outer = angle("outer_angle", Need::Required);
  if (outer) light.outer_degrees = *outer;
  if (!light.smooth_edge) {
    table.inapplicable("inner_angle", "a hard edge has only the outer angle");
  } else if (const auto inner = angle("inner_angle", Need::Required); inner && outer) {
    if (*inner < *outer)
      light.inner_degrees = *inner;
    else
      table.error("inner_angle", "scene-out-of-range",
                  fmt::format("must be below outer_angle ({}) for a smooth edge, got {}",
                              format_number(*outer), format_number(*inner)));
  }
  read_attenuation(table, light);
}

Light read_one_light(TableReader& table) {
  Light light;
  if (const auto color = table.vec3("color", Need::Required)) {
    check_color(table, "color", std::array{color->r, color->g, color->b});
    light.color = *color;
  }
  static constexpr std::array<std::string_view, 3> kKinds{"directional", "point", "spot"};
  const auto kind = table.choice("kind", Need::Required, kKinds);
  if (!kind) return light;  // which keys apply depends on the kind
  if (*kind != 2) {
    for (std::string_view key : {"inner_angle", "outer_angle", "edge"})
      table.inapplicable(key, "only a spot light has a cone");
  }
  if (*kind == 0)
    read_directional(table, light);
  else if (*kind == 1)
    read_point(table, light);
  else
    read_spot(table, light);
  return light;
}

}  // namespace

void read_light(TableReader& table, Scene& scene) { scene.lights = {read_one_light(table)}; }

void read_lights_entry(TableReader& table, Scene& scene) {
  scene.lights.push_back(read_one_light(table));
}

void read_ambient(TableReader& table, Scene& scene) {
  if (const auto color = table.vec3("color", Need::Required)) {
    check_color(table, "color", std::array{color->r, color->g, color->b});
    scene.ambient = *color;
  }
}

void check_lighting_terms(const toml::table& document, const Scene& scene, const ReadContext& ctx) {
  const toml::node* one = document.get("light");
  const toml::node* several = document.get("lights");
  if (one == nullptr && several == nullptr)
    ctx.error(location_of(document.source()), "scene-missing-field",
              "missing required table [light] (or [[lights]], for one to 8 lights)");
  if (one != nullptr && several != nullptr)
    ctx.error(location_of(several->source()), "scene-invalid-value",
              "lights: a scene has [light] or [[lights]], not both");
  const toml::table* material = document["material"].as_table();
  if (material == nullptr || scene.model.specular != Specular::None) return;
  const TableReader table(*material, "material", ctx);
  for (std::string_view key : {"specular_color", "shininess"})
    table.inapplicable(key, "the program adds no specular term ([lighting] specular)");
}

}  // namespace shadecheck::scene::detail
