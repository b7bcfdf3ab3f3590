// The programs one `check` command runs: the scene files of a directory, this shard's only, and
// no more than a command may run (docs/limits.md).
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "check/shard.h"
#include "report/diagnostic.h"

namespace shadecheck::check {

// Each program costs a child process per backend and its images in the report; a larger set is
// refused as a whole rather than run in part, and --shard splits it.
inline constexpr std::size_t kMaxPrograms = 4096;

struct ProgramSet {
  std::vector<std::filesystem::path> scene_files;  // in the order they run
  std::optional<ShardInfo> shard;                  // with --shard: the whole set it is a slice of
  bool input_error = false;                        // the command exits 2
};

// Every *.scene.toml in `dir` (not its subfolders), in file-name order, then shard K/N of them.
// Input errors, each in `diags`: `dir` is not a directory, it has no scene file, or the command
// would run more than kMaxPrograms (then none is listed).
ProgramSet program_set(const std::filesystem::path& dir, const std::optional<Shard>& shard,
                       Diagnostics& diags);

}  // namespace shadecheck::check
