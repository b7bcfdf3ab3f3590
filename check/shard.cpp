#include "check/shard.h"

#include <algorithm>
#include <charconv>

#include <fmt/format.h>

namespace shadecheck::check {

namespace {

// Whole decimal numbers only: "2", not "+2", " 2" or "2.0".
std::optional<std::size_t> whole_number(std::string_view text) {
  if (text.empty() || text.size() > 9) return std::nullopt;
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

void sort_by_file_name(std::vector<std::filesystem::path>& files) {
  // The check's own order (scene::find_scene_files); the full path breaks ties deterministically.
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
    if (a.filename() != b.filename()) return a.filename() < b.filename();
    return a < b;
  });
}

}  // namespace

std::optional<Shard> parse_shard(std::string_view text, std::string& error) {
  const auto slash = text.find('/');
  const auto k =
      slash == std::string_view::npos ? std::nullopt : whole_number(text.substr(0, slash));
  const auto n =
      slash == std::string_view::npos ? std::nullopt : whole_number(text.substr(slash + 1));
  if (!k || !n) {
    error =
        fmt::format("{}: expected K/N, two whole numbers such as 2/3 (the 2nd of 3 slices)", text);
    return std::nullopt;
  }
  if (*n == 0) {
    error = fmt::format("{}: N, the number of slices, must be at least 1", text);
    return std::nullopt;
  }
  if (*k == 0 || *k > *n) {
    error = fmt::format("{}: K counts the slices from 1 to N: 1/{} to {}/{}", text, *n, *n, *n);
    return std::nullopt;
  }
  return Shard{*k, *n};
}

std::string to_string(const Shard& shard) { return fmt::format("{}/{}", shard.index, shard.count); }

std::vector<std::filesystem::path> select_shard(std::vector<std::filesystem::path> scene_files,
                                                const Shard& shard) {
  sort_by_file_name(scene_files);
  std::vector<std::filesystem::path> slice;
  for (std::size_t i = shard.index - 1; i < scene_files.size(); i += shard.count)
    slice.push_back(scene_files[i]);
  return slice;
}

nlohmann::json shard_json(const ShardInfo& info, const std::vector<std::string>& backends) {
  return {{"index", info.shard.index},
          {"count", info.shard.count},
          {"programs_in_set", info.programs_in_set},
          {"set_digest", info.set_digest},
          {"backends", backends}};
}

std::string program_set_digest(std::vector<std::filesystem::path> scene_files) {
  sort_by_file_name(scene_files);
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const auto& file : scene_files) {
    for (const unsigned char c : file.filename().string() + '\n') {
      hash ^= c;
      hash *= 0x100000001b3ull;
    }
  }
  return fmt::format("{:016x}", hash);
}

}  // namespace shadecheck::check
