#include "scene/scene_reader.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "report/file_kind.h"
#include "scene/scene_tables.h"
#include "scene/table_reader.h"

namespace shadecheck::scene {

namespace {

constexpr std::string_view kSuffix = ".scene.toml";

// "LightedCube.scene.toml" -> "LightedCube": the default program name.
std::string program_name(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  if (name.ends_with(kSuffix)) name.resize(name.size() - kSuffix.size());
  return name;
}

// A scene is a page of TOML (the largest in the repository is under 3 KB); the same limit as a
// shader's (docs/limits.md), taken from the file system before anything is read, so that a huge
// or endless file (a FIFO, /dev/zero) is refused without being read or parsed.
constexpr std::uintmax_t kMaxSceneBytes = 1 << 20;

std::optional<std::string> read_text(const std::filesystem::path& path,
                                     const detail::ReadContext& ctx) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  std::string problem;
  if (!std::filesystem::exists(status))
    problem = "no such file";
  else if (std::filesystem::is_directory(status))
    problem = "is a directory";
  else if (!std::filesystem::is_regular_file(status))
    problem = not_regular_file_reason(status);
  else if (const auto bytes = std::filesystem::file_size(path, ec); !ec && bytes > kMaxSceneBytes) {
    ctx.error({}, "scene-too-large",
              fmt::format("scene file is {} bytes, over the limit of {} bytes for a scene", bytes,
                          kMaxSceneBytes));
    return std::nullopt;
  }
  // Opened only once the status says it is a regular file: opening a FIFO blocks until a writer
  // comes.
  std::ostringstream text;
  if (problem.empty()) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      problem = "cannot be opened for reading";
    } else {
      text << in.rdbuf();
      if (in.bad()) problem = "read failed";
    }
  }
  if (!problem.empty()) {
    ctx.error({}, "scene-unreadable", fmt::format("cannot read scene file: {}", problem));
    return std::nullopt;
  }
  return std::move(text).str();
}

// [[lights]]: each table read as one entry, "lights[1].color" in messages, no more than the spec
// allows.
void read_array_of_tables(const toml::node& node, const detail::TableSpec& spec,
                          const detail::TableReader& root, Scene& scene,
                          const detail::ReadContext& ctx) {
  const toml::array* array = node.as_array();
  if (!array || !array->is_array_of_tables()) {
    root.error(spec.name, "scene-wrong-type",
               fmt::format("expected an array of tables ([[{}]]), got {}", spec.name,
                           detail::describe(node.type())));
    return;
  }
  if (array->empty() || array->size() > spec.max_entries) {
    root.error(spec.name, "scene-out-of-range",
               fmt::format("expected 1 to {} [[{}]] tables, got {}", spec.max_entries, spec.name,
                           array->size()));
    return;
  }
  scene.lights.clear();
  for (std::size_t i = 0; i < array->size(); ++i) {
    detail::TableReader reader(*array->get(i)->as_table(), fmt::format("{}[{}]", spec.name, i),
                               spec.keys, ctx);
    spec.read(reader, scene);
  }
}

std::optional<Scene> read_document(const toml::table& document, const std::filesystem::path& path,
                                   const detail::ReadContext& ctx) {
  const int errors_before = ctx.diags->count(Severity::Error);
  Scene scene;
  scene.path = path;
  scene.name = program_name(path);
  scene.bindings = chapter_bindings();

  std::vector<std::string_view> names;
  for (const auto& spec : detail::table_specs()) names.push_back(spec.name);
  detail::TableReader root(document, "", names, ctx);  // reports unknown top-level keys
  for (const auto& spec : detail::table_specs()) {
    const toml::node* node = document.get(spec.name);
    if (!node) {
      if (spec.required) {
        ctx.error(root.where(), "scene-missing-field",
                  fmt::format("missing required table [{}]", spec.name));
      }
      continue;
    }
    if (spec.array) {
      read_array_of_tables(*node, spec, root, scene, ctx);
      continue;
    }
    const toml::table* table = node->as_table();
    if (!table) {
      root.error(spec.name, "scene-wrong-type",
                 fmt::format("expected a table, got {}", detail::describe(node->type())));
      continue;
    }
    detail::TableReader reader =
        spec.open ? detail::TableReader(*table, std::string(spec.name), ctx)
                  : detail::TableReader(*table, std::string(spec.name), spec.keys, ctx);
    spec.read(reader, scene);
  }
  detail::check_lighting_terms(document, scene, ctx);
  detail::check_texture_terms(document, scene, ctx);
  if (ctx.diags->count(Severity::Error) == errors_before)
    detail::check_uploaded_values(document, scene, ctx);
  if (ctx.diags->count(Severity::Error) > errors_before) return std::nullopt;
  return scene;
}

std::optional<Scene> read_scene_file(const std::filesystem::path& path, Diagnostics& diags) {
  const detail::ReadContext ctx{path.string(), path.parent_path(), &diags};
  const auto text = read_text(path, ctx);
  if (!text) return std::nullopt;
  toml::table document;
  try {
    document = toml::parse(*text, path.string());
  } catch (const toml::parse_error& error) {
    ctx.error(detail::location_of(error.source()), "scene-parse",
              fmt::format("not a valid TOML file: {}", error.description()));
    return std::nullopt;
  }
  return read_document(document, path, ctx);
}

}  // namespace

std::optional<Scene> read_scene(const std::filesystem::path& path, Diagnostics& diags) {
  try {
    return read_scene_file(path, diags);
  } catch (const std::exception& error) {  // e.g. std::bad_alloc: no exception leaves the library
    diags.error(path.string(), 0, 0, "scene-internal",
                fmt::format("scene reader failed: {}", error.what()));
    return std::nullopt;
  }
}

std::vector<std::filesystem::path> find_scene_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  try {
    std::error_code ec;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code type_ec;
      // Not only regular files: a FIFO or device named like a scene is listed, so that the reader
      // refuses it by name instead of the check passing over it in silence.
      if (it->path().filename().string().ends_with(kSuffix) && !it->is_directory(type_ec) &&
          !type_ec) {
        files.push_back(it->path());
      }
    }
  } catch (const std::exception&) {
    return {};  // only allocation can throw here; report "no scenes" rather than escape
  }
  std::sort(files.begin(), files.end(),
            [](const auto& a, const auto& b) { return a.filename() < b.filename(); });
  return files;
}

}  // namespace shadecheck::scene
