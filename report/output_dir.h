// The folders shadecheck writes, and the rule that keeps them from taking a user's files with
// them: every folder a command writes carries a marker (kOutputMarker) that names the command
// and lists what it wrote, and a command replaces only a folder that is absent, empty, or holds
// nothing but the marker and what the marker lists. Anything else in it is refused (rule
// "output-dir") unless the caller passes force (the commands' --force).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/diagnostic.h"

namespace shadecheck {

inline constexpr std::string_view kOutputMarker = ".shadecheck-output";

// Whether `dir` may be replaced whole by `command`'s output ("check --report"): it is absent,
// empty, or every entry in it is the marker or one the marker lists. Otherwise, unless `force`,
// an error naming the folder and what is in it. Never passes a path that is not a folder (a
// file, a symbolic link), force or not.
bool may_replace_output_dir(const std::filesystem::path& dir, std::string_view command, bool force,
                            Diagnostics& diags);

// Writes the folder `dir` whole: `fill` writes the files into a fresh staging folder beside it,
// the marker is added listing them, and the staging folder is then swapped in with one rename
// (the previous folder, replaced in the same step, is removed after). A failure, in `fill` or
// after, leaves `dir` exactly as it was. Checks may_replace_output_dir first. Nothing outside
// `dir` is touched but its own staging folders (".NAME.staging-*" carrying the marker), which an
// interrupted run may have left beside it.
bool write_output_dir(const std::filesystem::path& dir, std::string_view command, bool force,
                      const std::function<bool(const std::filesystem::path& staging)>& fill,
                      Diagnostics& diags);

// write_output_dir in two steps, for a command that writes some files while it runs (check
// --report writes each run's images once it is judged, so that it need not hold them all):
// open_output_dir makes the staging folder (or gives an error and nothing), commit_output_dir
// fills, marks and swaps it in as write_output_dir does, and abandon_output_dir removes it.
// A staging folder neither committed nor abandoned (the process killed) carries the marker, and
// the next open beside it removes it.
std::optional<std::filesystem::path> open_output_dir(const std::filesystem::path& dir,
                                                     std::string_view command, bool force,
                                                     Diagnostics& diags);
bool commit_output_dir(const std::filesystem::path& dir, const std::filesystem::path& staging,
                       std::string_view command, bool force,
                       const std::function<bool(const std::filesystem::path& staging)>& fill,
                       Diagnostics& diags);
void abandon_output_dir(const std::filesystem::path& staging);
// abandon_output_dir for a signal handler: system calls only, no allocation. The staging folder
// holds files only; one a thread renames into it meanwhile is caught by trying again. Returns
// whether the folder is gone.
bool abandon_output_dir_from_signal(const char* staging);

// For a command that writes single files into a folder it shares with other files (port
// --out-dir): whether each of `names` may be written into `dir`. A name that does not exist
// there may; one that does only if the marker in `dir` lists it (this command wrote it before)
// or `force`. Otherwise an error naming the file.
bool may_write_files(const std::filesystem::path& dir, const std::vector<std::string>& names,
                     std::string_view command, bool force, Diagnostics& diags);

// Adds `names` to the marker in `dir` (creating it), so that a later run may overwrite them.
bool record_written_files(const std::filesystem::path& dir, const std::vector<std::string>& names,
                          std::string_view command, Diagnostics& diags);

// Whether `file` lies inside the folder `dir` (lexically, after making both absolute): a file
// written there before the folder is swapped in would be swapped away with the old folder.
bool is_inside(const std::filesystem::path& file, const std::filesystem::path& dir);

}  // namespace shadecheck
