// [mesh] and [uniforms]: the optional tables the extremes catalogue needs (docs/extremes.md).
// They let a scene ask for what the chapter never does and the other tables rightly refuse:
// scaled normals (zero, denormal, huge), and uniform values outside 0..1 or not finite at all.
// [uniforms] also sets the uniforms a program has beyond the lighting model's.
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "scene/scene_tables.h"

namespace shadecheck::scene::detail {

namespace {

constexpr std::array<std::string_view, 4> kLightKeys{"light_color", "light_direction",
                                                     "light_position", "ambient_light"};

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

// Appends a [uniforms] value's numbers to `out`, flattening nested arrays; false (after
// reporting) on anything else or on a mix of booleans and numbers.
bool read_literal(TableReader& table, const std::string& key, const toml::node& node,
                  UniformLiteral& out, int depth) {
  if (const auto* array = node.as_array()) {
    if (depth >= 2 || array->empty()) {
      table.context().error(location_of(node.source()), "scene-wrong-type",
                            fmt::format("{}: expected a number, a boolean or an array of them "
                                        "(nested at most twice, for arrays of vectors)",
                                        table.path(key)));
      return false;
    }
    for (const toml::node& element : *array)
      if (!read_literal(table, key, element, out, depth + 1)) return false;
    return true;
  }
  const bool boolean = node.is_boolean();
  if (!boolean && !node.is_integer() && !node.is_floating_point()) {
    table.context().error(location_of(node.source()), "scene-wrong-type",
                          fmt::format("{}: expected a number or a boolean, got {}", table.path(key),
                                      describe(node.type())));
    return false;
  }
  if (!out.values.empty() && boolean != out.booleans) {
    table.context().error(location_of(node.source()), "scene-wrong-type",
                          fmt::format("{}: mixes booleans and numbers", table.path(key)));
    return false;
  }
  out.booleans = boolean;
  if (boolean) {
    out.values.push_back(node.as_boolean()->get() ? 1.0 : 0.0);
  } else if (const auto* integer = node.as_integer()) {
    out.values.push_back(static_cast<double>(integer->get()));
  } else {
    out.values.push_back(node.as_floating_point()->get());
    out.integers = false;
  }
  return true;
}

// The uniform-name entries of [uniforms]: values for uniforms the model does not own.
void read_uniform_values(TableReader& table, Scene& scene) {
  // In the file's order, so that the messages are: the table itself is ordered by key.
  std::vector<std::pair<const toml::key*, const toml::node*>> entries;
  for (auto&& [name, node] : table.table()) entries.emplace_back(&name, &node);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const Location x = location_of(a.first->source()), y = location_of(b.first->source());
    return std::pair(x.line, x.column) < std::pair(y.line, y.column);
  });
  for (const auto& [name_ptr, node_ptr] : entries) {
    const toml::key& name = *name_ptr;
    const toml::node& node = *node_ptr;
    const std::string key(name.str());
    if (std::find(kLightKeys.begin(), kLightKeys.end(), key) != kLightKeys.end()) continue;
    // A near miss of a light key is a typo of it, not a uniform of the program's.
    if (const std::string_view near = closest_key(key, kLightKeys); !near.empty()) {
      table.context().error(
          location_of(name.source()), "scene-unknown-key",
          fmt::format("{}: unknown key (did you mean '{}'?)", table.path(key), near));
      continue;
    }
    if (!is_uniform_name(key) || key.find("[]") != std::string::npos) {
      table.context().error(
          location_of(name.source()), "scene-unknown-key",
          fmt::format("{}: not a uniform's name (\"u_Gamma\", \"u_Material.mode\")",
                      table.path(key)));
      continue;
    }
    UniformLiteral literal;
    literal.line = location_of(node.source()).line;
    if (read_literal(table, key, node, literal, 0)) scene.uniform_values[key] = std::move(literal);
  }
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
// Every other key names a uniform of the program's own, set as written.
void read_uniforms(TableReader& table, Scene& scene) {
  read_uniform_values(table, scene);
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
