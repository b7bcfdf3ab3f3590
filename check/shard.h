// `check --shard K/N`: a deterministic slice of a directory's programs, so that a CI job
// matrix can spread one check over N machines and `shadecheck merge` can put it back together.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadecheck::check {

struct Shard {
  std::size_t index = 1;  // K, counting from 1
  std::size_t count = 1;  // N
};

// "K/N" with 1 <= K <= N; otherwise the reason ("4/3: K counts ..."), for a person who typed it.
std::optional<Shard> parse_shard(std::string_view text, std::string& error);
std::string to_string(const Shard& shard);  // "K/N"

// What a sharded run records, so that merge can tell a complete set of shards from an
// overlapping or incomplete one, and shards of one program set from shards of two.
struct ShardInfo {
  Shard shard;
  std::size_t programs_in_set = 0;  // scene files in the whole directory
  std::string set_digest;           // of their file names, in order (16 hex digits)
};

// The check JSON's "shard": {"index", "count", "programs_in_set", "set_digest", "backends"}; the
// backends, because the shards of a backend x shard job matrix form one set per backend list.
nlohmann::json shard_json(const ShardInfo& info, const std::vector<std::string>& backends);

// The scene files shard K/N runs: the K-th of every N in file-name order (the order the check
// runs them), so the slices are balanced to one program, each program is in exactly one, and
// the slice does not depend on the order the directory lists its files in.
std::vector<std::filesystem::path> select_shard(std::vector<std::filesystem::path> scene_files,
                                                const Shard& shard);

// FNV-1a over the scene files' names in file-name order.
std::string program_set_digest(std::vector<std::filesystem::path> scene_files);

}  // namespace shadecheck::check
