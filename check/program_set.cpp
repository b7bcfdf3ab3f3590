#include "check/program_set.h"

#include <fmt/format.h>

#include "scene/scene_reader.h"

namespace shadecheck::check {

ProgramSet program_set(const std::filesystem::path& dir, const std::optional<Shard>& shard,
                       Diagnostics& diags) {
  ProgramSet set;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    diags.error(dir.string(), 0, 0, "input", "not a directory of programs");
    set.input_error = true;
    return set;
  }
  set.scene_files = scene::find_scene_files(dir);
  if (set.scene_files.empty()) {
    diags.error(dir.string(), 0, 0, "input", "no *.scene.toml files: nothing to check");
    set.input_error = true;
  }
  if (shard) {  // a shard may be empty; only an empty directory is an error
    set.shard = ShardInfo{*shard, set.scene_files.size(), program_set_digest(set.scene_files)};
    set.scene_files = select_shard(std::move(set.scene_files), *shard);
  }
  if (set.scene_files.size() > kMaxPrograms) {
    diags.error(
        dir.string(), 0, 0, "input",
        fmt::format(
            "{} programs to run; one command runs at most {} (split the set with --shard K/N)",
            set.scene_files.size(), kMaxPrograms));
    set.scene_files.clear();
    set.input_error = true;
  }
  return set;
}

}  // namespace shadecheck::check
