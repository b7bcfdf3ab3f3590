// Typed access to one table of a scene file. Every problem becomes a "scene-" diagnostic at the
// line and column toml++ recorded, and reading goes on, so one pass reports every error in the
// file. Internal to the scene reader: nothing outside scene/ includes it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <toml++/toml.h>

#include "report/diagnostic.h"

namespace shadecheck::scene::detail {

struct Location {
  int line = 0;  // 1-based; 0 when the problem is not at any line
  int column = 0;
};

Location location_of(const toml::source_region& region);

// What every table reader shares: the file the diagnostics name and where they go.
struct ReadContext {
  std::string file;                 // the scene file as the caller named it
  std::filesystem::path directory;  // shader paths are relative to it
  Diagnostics* diags = nullptr;
  void error(Location where, std::string rule, std::string message) const;
};

// The closest of candidates to word (edit distance), or empty when none is close enough
// to be a plausible typo.
std::string_view closest_key(std::string_view word, std::span<const std::string_view> candidates);

enum class Need { Required, Optional };

class TableReader {
 public:
  // keys: every key the table may hold; any other key is reported at once as unknown, with the
  // closest known key as a suggestion. path: "light", or "model.steps[1]" for nested tables.
  TableReader(const toml::table& table, std::string path, std::span<const std::string_view> keys,
              const ReadContext& ctx);
  // A table whose keys are names the scene chooses ([bindings], [provenance]): no unknown keys.
  TableReader(const toml::table& table, std::string path, const ReadContext& ctx)
      : table_(&table), path_(std::move(path)), ctx_(&ctx) {}

  bool has(std::string_view key) const { return table_->get(key) != nullptr; }
  // "light.color"; keys that are not bare TOML keys are quoted: provenance."light.color".
  std::string path(std::string_view key) const;
  const std::string& path() const { return path_; }
  Location where() const { return location_of(table_->source()); }
  Location where(std::string_view key) const;  // the value's location, else the table's
  const ReadContext& context() const { return *ctx_; }
  const toml::table& table() const { return *table_; }

  // Each returns nullopt (after reporting) when the key is absent, mistyped or invalid.
  std::optional<double> number(std::string_view key, Need need);
  std::optional<std::int64_t> integer(std::string_view key, Need need);
  std::optional<std::string> string(std::string_view key, Need need);
  std::optional<bool> boolean(std::string_view key, Need need);
  std::optional<glm::dvec3> vec3(std::string_view key, Need need);
  std::optional<glm::dvec4> vec4(std::string_view key, Need need);
  // A string that must be one of choices; the index of the one given.
  std::optional<std::size_t> choice(std::string_view key, Need need,
                                    std::span<const std::string_view> choices);

  // Reports a missing required key; why, when given, is appended in parentheses.
  void missing(std::string_view key, std::string_view why = {}) const;
  // Reports key, when present, as not applying here (e.g. divisions on a cube).
  void inapplicable(std::string_view key, std::string_view why) const;
  void error(std::string_view key, std::string rule, std::string_view problem) const;

 private:
  const toml::node* require(std::string_view key, Need need) const;
  std::optional<std::vector<double>> numbers(std::string_view key, Need need, std::size_t count);

  const toml::table* table_;
  std::string path_;
  const ReadContext* ctx_;
};

// "an integer", "a string", ... for wrong-type messages.
std::string_view describe(toml::node_type type);
// A number as a message shows it: 0.5, 400, nan, inf.
std::string format_number(double value);

}  // namespace shadecheck::scene::detail
