// [mesh] and [uniforms]: the optional tables the extremes catalogue needs (docs/extremes.md).
// They let a scene ask for what the chapter never does and the other tables rightly refuse:
// scaled normals (zero, denormal, huge), and uniform values outside 0..1 or not finite at all.
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "scene/scene_tables.h"

namespace shadecheck::scene::detail {

namespace {

// Three numbers, any of them NaN or infinite (TOML's nan, inf, -inf): a [uniforms] value is
// uploaded exactly as written, so nothing here may be refused for being extreme.
std::optional<glm::dvec3> any_vec3(TableReader& table, std::string_view key) {
  const toml::node* node = table.table().get(key);
  if (!node) return std::nullopt;
  const toml::array* array = node->as_array();
  if (!array) {
    table.error(key, "scene-wrong-type",
                fmt::format("expected an array of 3 numbers, got {}", describe(node->type())));
    return std::nullopt;
  }
  if (array->size() != 3) {
    table.error(key, "scene-vector-length",
                fmt::format("expected 3 numbers, got {}", array->size()));
    return std::nullopt;
  }
  glm::dvec3 v(0.0);
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::node& element = *array->get(i);
    if (const auto* integer = element.as_integer()) {
      v[static_cast<int>(i)] = static_cast<double>(integer->get());
    } else if (const auto* floating = element.as_floating_point()) {
      v[static_cast<int>(i)] = floating->get();
    } else {
      table.context().error(location_of(element.source()), "scene-wrong-type",
                            fmt::format("{}[{}]: expected a number, got {}", table.path(key), i,
                                        describe(element.type())));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return v;
}

}  // namespace

void read_mesh(TableReader& table, Scene& scene) {
  // Finite, but zero, denormal (1e-40 is one in fp32) and huge (1e30) are all allowed: those
  // are the cases this exists for.
  if (const auto scale = table.number("normal_scale", Need::Optional))
    scene.mesh.normal_scale = *scale;
  if (const auto normalize = table.boolean("normalize_normals", Need::Optional))
    scene.mesh.normalize_normals = *normalize;
}

// The light uniforms it sets are the first light's: the extremes catalogue's scenes have one.
void read_uniforms(TableReader& table, Scene& scene) {
  Light& light = scene.lights.front();
  const bool point = light.kind != LightKind::Directional;
  auto take = [&](std::string_view key, auto&& assign) {
    if (!table.has(key)) return;
    if (scene.lights.size() > 1) {
      table.error(key, "scene-inapplicable-key",
                  "sets one light's uniform, and the scene has several ([[lights]])");
      return;
    }
    if (const auto v = any_vec3(table, key)) {
      assign(*v);
      scene.uniform_overrides.emplace_back(key);
    }
  };
  if (point)
    table.inapplicable("light_direction",
                       "a point light has no direction uniform (use light_position)");
  else
    table.inapplicable("light_position",
                       "a directional light has no position uniform (use light_direction)");
  take("light_color", [&](const glm::dvec3& v) { light.color = v; });
  take("ambient_light", [&](const glm::dvec3& v) { scene.ambient = v; });
  if (point)
    take("light_position", [&](const glm::dvec3& v) { light.position = v; });
  else
    take("light_direction", [&](const glm::dvec3& v) { light.direction = v; });
}

}  // namespace shadecheck::scene::detail
