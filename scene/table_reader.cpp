#include "scene/table_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

namespace shadecheck::scene::detail {

Location location_of(const toml::source_region& region) {
  if (!region.begin) return {};
  return {static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

void ReadContext::error(Location where, std::string rule, std::string message) const {
  diags->error(file, where.line, where.column, std::move(rule), std::move(message));
}

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string join(std::span<const std::string_view> words) {
  std::string out;
  for (std::string_view w : words) {
    if (!out.empty()) out += ", ";
    out += w;
  }
  return out;
}

}  // namespace

std::string_view closest_key(std::string_view word, std::span<const std::string_view> candidates) {
  std::string_view best;
  std::size_t best_distance = 0;
  for (std::string_view candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    if (best.empty() || d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  // A third of the longer word, at least 2: "colour"->"color" and "fov"->"fovy" qualify,
  // "foo"->"kind" does not.
  const std::size_t limit = std::max<std::size_t>(2, std::max(word.size(), best.size()) / 3);
  return best_distance <= limit ? best : std::string_view{};
}

std::string_view describe(toml::node_type type) {
  switch (type) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::string format_number(double value) { return fmt::format("{}", value); }

TableReader::TableReader(const toml::table& table, std::string path,
                         std::span<const std::string_view> keys, const ReadContext& ctx)
    : table_(&table), path_(std::move(path)), ctx_(&ctx) {
  for (auto&& [key, node] : table) {
    if (std::find(keys.begin(), keys.end(), key.str()) != keys.end()) continue;
    const std::string_view suggestion = closest_key(key.str(), keys);
    const std::string hint = suggestion.empty() ? fmt::format("known keys: {}", join(keys))
                                                : fmt::format("did you mean '{}'?", suggestion);
    ctx.error(location_of(key.source()), "scene-unknown-key",
              fmt::format("{}: unknown key ({})", this->path(key.str()), hint));
  }
}

std::string TableReader::path(std::string_view key) const {
  const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  const std::string shown = bare ? std::string(key) : fmt::format("\"{}\"", key);
  return path_.empty() ? shown : fmt::format("{}.{}", path_, shown);
}

Location TableReader::where(std::string_view key) const {
  const toml::node* node = table_->get(key);
  return node ? location_of(node->source()) : where();
}

void TableReader::missing(std::string_view key, std::string_view why) const {
  std::string message = fmt::format("missing required field '{}'", path(key));
  if (!why.empty()) message += fmt::format(" ({})", why);
  ctx_->error(where(), "scene-missing-field", std::move(message));
}

void TableReader::inapplicable(std::string_view key, std::string_view why) const {
  if (!has(key)) return;
  error(key, "scene-inapplicable-key", why);
}

void TableReader::error(std::string_view key, std::string rule, std::string_view problem) const {
  ctx_->error(where(key), std::move(rule), fmt::format("{}: {}", path(key), problem));
}

const toml::node* TableReader::require(std::string_view key, Need need) const {
  const toml::node* node = table_->get(key);
  if (!node && need == Need::Required) missing(key);
  return node;
}

namespace {

// A TOML integer or float as a double; reports wrong types and NaN or infinity.
std::optional<double> as_finite_number(const toml::node& node, const std::string& path,
                                       const ReadContext& ctx) {
  double value = 0.0;
  if (const auto* i = node.as_integer()) {
    value = static_cast<double>(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    value = f->get();
  } else {
    ctx.error(location_of(node.source()), "scene-wrong-type",
              fmt::format("{}: expected a number, got {}", path, describe(node.type())));
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    ctx.error(location_of(node.source()), "scene-non-finite",
              fmt::format("{}: expected a finite number, got {}", path, format_number(value)));
    return std::nullopt;
  }
  return value;
}

}  // namespace

std::optional<double> TableReader::number(std::string_view key, Need need) {
  const toml::node* node = require(key, need);
  if (!node) return std::nullopt;
  return as_finite_number(*node, path(key), *ctx_);
}

std::optional<std::int64_t> TableReader::integer(std::string_view key, Need need) {
  const toml::node* node = require(key, need);
  if (!node) return std::nullopt;
  if (const auto* i = node->as_integer()) return i->get();
  error(key, "scene-wrong-type",
        fmt::format("expected an integer, got {}", describe(node->type())));
  return std::nullopt;
}

std::optional<std::string> TableReader::string(std::string_view key, Need need) {
  const toml::node* node = require(key, need);
  if (!node) return std::nullopt;
  if (const auto* s = node->as_string()) return s->get();
  error(key, "scene-wrong-type", fmt::format("expected a string, got {}", describe(node->type())));
  return std::nullopt;
}

std::optional<bool> TableReader::boolean(std::string_view key, Need need) {
  const toml::node* node = require(key, need);
  if (!node) return std::nullopt;
  if (const auto* b = node->as_boolean()) return b->get();
  error(key, "scene-wrong-type",
        fmt::format("expected true or false, got {}", describe(node->type())));
  return std::nullopt;
}

std::optional<std::vector<double>> TableReader::numbers(std::string_view key, Need need,
                                                        std::size_t count) {
  const toml::node* node = require(key, need);
  if (!node) return std::nullopt;
  const toml::array* array = node->as_array();
  if (!array) {
    error(key, "scene-wrong-type",
          fmt::format("expected an array of {} numbers, got {}", count, describe(node->type())));
    return std::nullopt;
  }
  if (array->size() != count) {
    error(key, "scene-vector-length",
          fmt::format("expected {} numbers, got {}", count, array->size()));
    return std::nullopt;
  }
  std::vector<double> values;
  bool ok = true;
  for (std::size_t i = 0; i < count; ++i) {  // check every element so each bad one is reported
    const auto value = as_finite_number(*array->get(i), fmt::format("{}[{}]", path(key), i), *ctx_);
    ok = ok && value.has_value();
    values.push_back(value.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return values;
}

std::optional<glm::dvec3> TableReader::vec3(std::string_view key, Need need) {
  const auto v = numbers(key, need, 3);
  if (!v) return std::nullopt;
  return glm::dvec3((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<glm::dvec4> TableReader::vec4(std::string_view key, Need need) {
  const auto v = numbers(key, need, 4);
  if (!v) return std::nullopt;
  return glm::dvec4((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
}

std::optional<std::size_t> TableReader::choice(std::string_view key, Need need,
                                               std::span<const std::string_view> choices) {
  const auto text = string(key, need);
  if (!text) return std::nullopt;
  const auto it = std::find(choices.begin(), choices.end(), *text);
  if (it != choices.end()) return static_cast<std::size_t>(it - choices.begin());
  std::string expected;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) expected += i + 1 == choices.size() ? " or " : ", ";
    expected += fmt::format("\"{}\"", choices[i]);
  }
  error(key, "scene-invalid-value", fmt::format("expected {}, got \"{}\"", expected, *text));
  return std::nullopt;
}

}  // namespace shadecheck::scene::detail
