// Reads a scene file (docs/scene-format.md) into a Scene, reporting every problem in it.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "report/diagnostic.h"
#include "scene/scene.h"

namespace shadecheck::scene {

// The scene in path, or nullopt when the file has any error; every error is added to diags
// (rule ids start with "scene-"). Shader paths are resolved against the scene file's folder.
// Never throws.
std::optional<Scene> read_scene(const std::filesystem::path& path, Diagnostics& diags);

// Every *.scene.toml directly under dir, sorted by name; a program = scene + its two shaders.
// Empty when dir cannot be read. Never throws.
std::vector<std::filesystem::path> find_scene_files(const std::filesystem::path& dir);

// The semantics a [bindings] entry may name ("position", "light_color", ...).
std::span<const std::string_view> binding_semantics();
// Whether a semantic is one light's value ("light_color"): such a one may name a light by its
// index in the scene, "light_color[1]"; without one it stands for every light (an array).
bool is_light_semantic(std::string_view semantic);
// "light_color[1]" -> ("light_color", 1); a semantic without an index -> (it, none).
std::pair<std::string_view, std::optional<std::size_t>> split_semantic(std::string_view semantic);
// The chapter's shader interface names and their semantics; a scene's bindings start from these.
const std::map<std::string, std::string>& chapter_bindings();

}  // namespace shadecheck::scene
