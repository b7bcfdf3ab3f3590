// [bindings] (shader interface name -> semantic) and [provenance] (field -> where its value is
// from).
#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "scene/scene_reader.h"
#include "scene/scene_tables.h"

namespace shadecheck::scene {

std::span<const std::string_view> binding_semantics() {
  static constexpr std::array<std::string_view, 23> kSemantics{
      "position",        "normal",          "color",        "mvp_matrix",
      "model_matrix",    "normal_matrix",   "light_color",  "light_direction",
      "light_position",  "ambient_light",   "eye_position", "light_attenuation",
      "light_inner_cos", "light_outer_cos", "shininess",    "specular_color",
      "emissive_color",  "base_color",      "tex_coord",    "sampler",
      "world_normal",    "world_position",  "vertex_color"};
  return kSemantics;
}

bool is_light_semantic(std::string_view semantic) { return semantic.starts_with("light_"); }

const std::map<std::string, std::string>& chapter_bindings() {
  // The names Listings 8.1 to 8.5 use.
  static const std::map<std::string, std::string> kBindings{{"a_Position", "position"},
                                                            {"a_Normal", "normal"},
                                                            {"a_Color", "color"},
                                                            {"u_MvpMatrix", "mvp_matrix"},
                                                            {"u_ModelMatrix", "model_matrix"},
                                                            {"u_NormalMatrix", "normal_matrix"},
                                                            {"u_LightColor", "light_color"},
                                                            {"u_LightDirection", "light_direction"},
                                                            {"u_LightPosition", "light_position"},
                                                            {"u_AmbientLight", "ambient_light"},
                                                            {"v_Normal", "world_normal"},
                                                            {"v_Position", "world_position"},
                                                            {"v_Color", "vertex_color"}};
  return kBindings;
}

std::pair<std::string_view, std::optional<std::size_t>> split_semantic(std::string_view semantic) {
  const std::size_t open = semantic.find('[');
  if (open == std::string_view::npos || !semantic.ends_with(']')) return {semantic, std::nullopt};
  const std::string_view index = semantic.substr(open + 1, semantic.size() - open - 2);
  if (!std::all_of(index.begin(), index.end(),
                   [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) ||
      index.empty() || index.size() > 3)
    return {semantic, std::nullopt};
  return {semantic.substr(0, open), static_cast<std::size_t>(std::stoi(std::string(index)))};
}

namespace detail {

namespace {

bool is_identifier(std::string_view name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front()))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

bool is_digits(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

// Every path a provenance key may name: "light", "light.color", ... ([bindings] keys are free).
std::vector<std::string> field_paths() {
  std::vector<std::string> paths;
  for (const TableSpec& spec : table_specs()) {
    paths.emplace_back(spec.name);
    for (std::string_view key : spec.keys) paths.push_back(fmt::format("{}.{}", spec.name, key));
  }
  return paths;
}

bool names_field(std::string_view path, const std::vector<std::string>& paths) {
  // "model.steps[1]" names the step; strip one trailing index.
  if (path.ends_with(']')) {
    const auto open = path.rfind('[');
    const auto digits = path.substr(open == std::string_view::npos ? 0 : open + 1);
    if (open == std::string_view::npos || digits.size() < 2 ||
        !std::all_of(digits.begin(), digits.end() - 1,
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      return false;
    path = path.substr(0, open);
  }
  if (path.starts_with("bindings.")) return is_identifier(path.substr(9));
  return std::find(paths.begin(), paths.end(), path) != paths.end();
}

}  // namespace

bool is_uniform_name(std::string_view name) {
  while (true) {
    const std::size_t dot = name.find('.');
    std::string_view part = name.substr(0, dot);
    if (part.ends_with(']')) {
      const std::size_t open = part.find('[');
      if (open == std::string_view::npos) return false;
      const std::string_view index = part.substr(open + 1, part.size() - open - 2);
      if (!index.empty() && !is_digits(index)) return false;
      part = part.substr(0, open);
    }
    if (!is_identifier(part)) return false;
    if (dot == std::string_view::npos) return true;
    name = name.substr(dot + 1);
  }
}

void read_bindings(TableReader& table, Scene& scene) {
  std::map<std::string, std::string> by_semantic;  // semantic -> the name bound to it here
  for (auto&& [key, node] : table.table()) {
    const std::string name(key.str());
    if (!is_uniform_name(name)) {
      table.context().error(
          location_of(key.source()), "scene-invalid-value",
          fmt::format("{}: not a GLSL identifier or a uniform's part (\"u_Lights[0].color\")",
                      table.path(name)));
      continue;
    }
    const auto* semantic = node.as_string();
    if (!semantic) {
      table.error(
          name, "scene-wrong-type",
          fmt::format("expected a semantic name (a string), got {}", describe(node.type())));
      continue;
    }
    const auto semantics = binding_semantics();
    const auto [base, light] = split_semantic(semantic->get());
    if (std::find(semantics.begin(), semantics.end(), base) == semantics.end()) {
      const std::string_view suggestion = closest_key(base, semantics);
      table.error(name, "scene-invalid-value",
                  suggestion.empty() ? fmt::format("unknown semantic '{}'", semantic->get())
                                     : fmt::format("unknown semantic '{}' (did you mean '{}'?)",
                                                   semantic->get(), suggestion));
      continue;
    }
    if (light && !is_light_semantic(base)) {
      table.error(name, "scene-invalid-value",
                  fmt::format("'{}': only a light's semantic names one light with [i]", base));
      continue;
    }
    if (light && *light >= scene.lights.size()) {
      table.error(name, "scene-out-of-range",
                  fmt::format("'{}' names light {}, and the scene has {} light{}", semantic->get(),
                              *light, scene.lights.size(), scene.lights.size() == 1 ? "" : "s"));
      continue;
    }
    const auto [it, inserted] = by_semantic.emplace(semantic->get(), name);
    if (!inserted) {
      table.error(
          name, "scene-duplicate-binding",
          fmt::format("semantic '{}' is already bound to '{}'", semantic->get(), it->second));
    }
  }
  // A scene's binding replaces the chapter's name for that semantic.
  for (const auto& [semantic, name] : by_semantic) {
    // Init-captures: clang 14 cannot capture structured bindings (P1091, clang 16).
    std::erase_if(scene.bindings, [&semantic = semantic, &name = name](const auto& entry) {
      return entry.second == semantic || entry.first == name;
    });
    scene.bindings[name] = semantic;
  }
}

void read_provenance(TableReader& table, Scene& scene) {
  static constexpr std::array<std::string_view, 3> kSources{"chapter: ", "samples: ", "chosen: "};
  const std::vector<std::string> paths = field_paths();
  const std::vector<std::string_view> candidates(paths.begin(), paths.end());
  for (auto&& [key, node] : table.table()) {
    const std::string field(key.str());
    if (!names_field(field, paths)) {
      const std::string_view suggestion = closest_key(field, candidates);
      const std::string hint =
          suggestion.empty() ? std::string{} : fmt::format(" (did you mean '{}'?)", suggestion);
      table.context().error(location_of(key.source()), "scene-unknown-key",
                            fmt::format("{}: names no scene field{}", table.path(field), hint));
      continue;
    }
    const auto* source = node.as_string();
    if (!source) {
      table.error(field, "scene-wrong-type",
                  fmt::format("expected a string, got {}", describe(node.type())));
      continue;
    }
    const std::string& text = source->get();
    const bool sourced =
        std::any_of(kSources.begin(), kSources.end(), [&](std::string_view prefix) {
          return text.starts_with(prefix) && text.size() > prefix.size();
        });
    if (!sourced) {
      table.error(
          field, "scene-invalid-value",
          fmt::format("expected \"chapter: ...\", \"samples: ...\" or \"chosen: ...\", got \"{}\"",
                      text));
      continue;
    }
    scene.provenance[field] = text;
  }
}

}  // namespace detail
}  // namespace shadecheck::scene
