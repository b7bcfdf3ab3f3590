#include "extremes/catalogue.h"

#include <algorithm>
#include <array>
#include <set>
#include <span>

#include <fmt/format.h>
#include <toml++/toml.h>

namespace shadecheck::extremes {

namespace {

constexpr std::string_view kRule = "extremes-catalogue";
constexpr std::array<std::string_view, 5> kCaseKeys{"name", "covers", "scene", "rule", "robust"};
constexpr std::array<std::string_view, 3> kRobustKeys{"change", "scene", "host"};

int line_of(const toml::node& node) {
  return node.source().begin ? static_cast<int>(node.source().begin.line) : 0;
}

class EntryReader {
 public:
  EntryReader(const toml::table& table, std::string where, const std::filesystem::path& file,
              Diagnostics& diags)
      : table_(table), where_(std::move(where)), file_(file.string()), diags_(diags) {}

  void only(std::span<const std::string_view> keys) {
    for (const auto& [key, node] : table_) {
      if (std::find(keys.begin(), keys.end(), key.str()) == keys.end()) {
        error(node, fmt::format("{}: unknown key '{}'", where_, key.str()));
      }
    }
  }
  std::optional<std::string> text(std::string_view key, bool required) {
    const toml::node* node = table_.get(key);
    if (!node) {
      if (required) error(table_, fmt::format("{}: missing '{}'", where_, key));
      return std::nullopt;
    }
    const auto* s = node->as_string();
    if (!s || s->get().empty()) {
      error(*node, fmt::format("{}.{}: expected a non-empty string", where_, key));
      return std::nullopt;
    }
    return s->get();
  }
  void error(const toml::node& at, std::string message) {
    diags_.error(file_, line_of(at), 0, std::string(kRule), std::move(message));
    ok_ = false;
  }
  bool ok() const { return ok_; }

 private:
  const toml::table& table_;
  std::string where_;
  std::string file_;
  Diagnostics& diags_;
  bool ok_ = true;
};

std::optional<HostChange> host_change(std::string_view name) {
  if (name == "none") return HostChange::None;
  if (name == "camera-relative") return HostChange::CameraRelative;
  if (name == "cofactor-normal-matrix") return HostChange::CofactorNormalMatrix;
  if (name == "unit-normals") return HostChange::UnitNormals;
  if (name == "cull-back-faces") return HostChange::CullBackFaces;
  return std::nullopt;
}

std::optional<std::filesystem::path> existing_scene(EntryReader& entry, const toml::node& at,
                                                    const std::string& where,
                                                    const std::filesystem::path& dir,
                                                    const std::string& name) {
  const auto path = (dir / name).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    entry.error(at, fmt::format("{}.scene: scene file '{}' not found (looked for {})", where, name,
                                path.string()));
    return std::nullopt;
  }
  return path;
}

std::optional<RobustVariant> read_robust(EntryReader& entry, const toml::node& node,
                                         const std::string& where,
                                         const std::filesystem::path& file,
                                         const std::filesystem::path& dir, Diagnostics& diags) {
  const toml::table* table = node.as_table();
  if (!table) {
    entry.error(node, fmt::format("{}: expected a table", where));
    return std::nullopt;
  }
  EntryReader robust(*table, where, file, diags);
  robust.only(kRobustKeys);
  RobustVariant variant;
  variant.change = robust.text("change", true).value_or("");
  if (const auto scene = robust.text("scene", false)) {
    if (auto path = existing_scene(robust, *table->get("scene"), where, dir, *scene))
      variant.scene = *path;
  }
  if (const auto host = robust.text("host", false)) {
    if (const auto change = host_change(*host))
      variant.host = *change;
    else
      robust.error(*table->get("host"),
                   fmt::format("{}.host: expected \"camera-relative\", \"cofactor-normal-matrix\", "
                               "\"unit-normals\" or \"cull-back-faces\", got \"{}\"",
                               where, *host));
  }
  if (variant.scene.empty() && variant.host == HostChange::None) {
    robust.error(
        *table,
        fmt::format("{}: names neither a scene nor a host change, so there is nothing to run",
                    where));
  }
  if (!robust.ok()) {
    entry.error(*table, fmt::format("{}: left out", where));
    return std::nullopt;
  }
  return variant;
}

std::optional<Catalogue> read(const std::filesystem::path& path, Diagnostics& diags) {
  std::error_code ec;
  const auto file = std::filesystem::is_directory(path, ec) ? path / "catalogue.toml" : path;
  toml::table document;
  try {
    document = toml::parse_file(file.string());
  } catch (const toml::parse_error& error) {
    const int line = error.source().begin ? static_cast<int>(error.source().begin.line) : 0;
    diags.error(file.string(), line, 0, std::string(kRule),
                fmt::format("cannot read the catalogue: {}", error.description()));
    return std::nullopt;
  }
  Catalogue catalogue{file, {}};
  const toml::array* cases = document.get_as<toml::array>("case");
  if (!cases || cases->empty()) {
    diags.error(file.string(), 0, 0, std::string(kRule), "the catalogue has no [[case]] entries");
    return catalogue;
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < cases->size(); ++i) {
    const std::string where = fmt::format("case[{}]", i);
    const toml::table* table = cases->get(i)->as_table();
    if (!table) {
      diags.error(file.string(), line_of(*cases->get(i)), 0, std::string(kRule),
                  fmt::format("{}: expected a table", where));
      continue;
    }
    EntryReader entry(*table, where, file, diags);
    entry.only(kCaseKeys);
    Case c;
    c.name = entry.text("name", true).value_or("");
    c.covers = entry.text("covers", true).value_or("");
    c.rule = entry.text("rule", false).value_or("");
    if (!c.name.empty() && !names.insert(c.name).second)
      entry.error(*table, fmt::format("{}: the name '{}' is taken", where, c.name));
    if (const auto scene = entry.text("scene", true)) {
      if (auto p = existing_scene(entry, *table->get("scene"), where, file.parent_path(), *scene))
        c.scene = *p;
    }
    if (const toml::node* robust = table->get("robust"))
      c.robust = read_robust(entry, *robust, where + ".robust", file, file.parent_path(), diags);
    if (entry.ok()) catalogue.cases.push_back(std::move(c));
  }
  return catalogue;
}

}  // namespace

std::string_view to_string(HostChange change) {
  switch (change) {
    case HostChange::None:
      return "none";
    case HostChange::CameraRelative:
      return "camera-relative";
    case HostChange::CofactorNormalMatrix:
      return "cofactor-normal-matrix";
    case HostChange::UnitNormals:
      return "unit-normals";
    case HostChange::CullBackFaces:
      return "cull-back-faces";
  }
  return "none";
}

std::optional<Catalogue> read_catalogue(const std::filesystem::path& path, Diagnostics& diags) {
  try {
    return read(path, diags);
  } catch (const std::exception& error) {  // allocation: no exception leaves the library
    diags.error(path.string(), 0, 0, std::string(kRule),
                fmt::format("catalogue reader failed: {}", error.what()));
    return std::nullopt;
  }
}

}  // namespace shadecheck::extremes
