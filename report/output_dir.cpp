#include "report/output_dir.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <fmt/format.h>

#include "report/atomic_file.h"

namespace shadecheck {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kRule = "output-dir";
constexpr std::string_view kHeader = "# Written by `shadecheck ";
constexpr std::uintmax_t kMaxMarkerBytes = 1 << 20;  // a marker lists file names: far below this

// `dir` made absolute, without "." or ".." or a trailing separator, so that its last component
// is the folder's own name ("report/" and "out/./report" are both ".../out/report").
fs::path normalised(const fs::path& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec).lexically_normal();
  if (ec) p = dir.lexically_normal();
  if (!p.has_filename() && p.has_relative_path()) p = p.parent_path();
  return p;
}

// The names the marker in `dir` lists, or nullopt when `dir` has no marker of shadecheck's.
std::optional<std::set<std::string>> read_marker(const fs::path& dir) {
  const fs::path path = dir / kOutputMarker;
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(path, ec)) ||
      fs::file_size(path, ec) > kMaxMarkerBytes || ec)
    return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || !line.starts_with(kHeader)) return std::nullopt;
  std::set<std::string> names;
  while (std::getline(in, line)) {
    if (line.starts_with("file: ")) names.insert(line.substr(6));
  }
  return names;
}

std::string marker_text(std::string_view command, bool whole_folder,
                        const std::set<std::string>& names) {
  std::string text =
      whole_folder
          ? fmt::format(
                "{}{}`: the whole folder is its output. Its next run replaces the folder whole,\n"
                "# and refuses to while the folder holds anything not listed here.\n",
                kHeader, command)
          : fmt::format(
                "{}{}`: the files listed here. Its next run overwrites only these;\n"
                "# it never removes a file, and never overwrites one not listed here.\n",
                kHeader, command);
  text += fmt::format("command: {}\n", command);
  for (const auto& name : names) text += "file: " + name + "\n";
  return text;
}

// "a, b/ and 3 more": the first few entries, folders with a trailing slash.
std::string describe_entries(const std::vector<fs::directory_entry>& entries) {
  constexpr std::size_t kShown = 5;
  std::vector<std::string> names;
  for (const auto& e : entries) {
    std::error_code ec;
    names.push_back(e.path().filename().string() +
                    (e.is_directory(ec) && !e.is_symlink(ec) ? "/" : ""));
  }
  std::sort(names.begin(), names.end());
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < kShown; ++i) text += (i ? ", " : "") + names[i];
  if (names.size() > kShown) text += fmt::format(" and {} more", names.size() - kShown);
  return text;
}

// A stale staging folder of `target` left by an interrupted run: our name and our marker.
bool is_own_staging(const fs::directory_entry& entry, const std::string& prefix) {
  std::error_code ec;
  return entry.path().filename().string().starts_with(prefix) && entry.is_directory(ec) &&
         !entry.is_symlink(ec) && read_marker(entry.path()).has_value();
}

}  // namespace

bool may_replace_output_dir(const fs::path& dir, std::string_view command, bool force,
                            Diagnostics& diags) {
  const fs::path target = normalised(dir);
  const std::string where = dir.string();
  if (!target.has_filename()) {
    diags.error(where, 0, 0, std::string(kRule),
                "the root folder cannot be an output folder; name a folder inside it");
    return false;
  }
  std::error_code ec;
  const auto status = fs::symlink_status(target, ec);
  if (!fs::exists(status)) return true;
  if (fs::is_symlink(status)) {
    diags.error(
        where, 0, 0, std::string(kRule),
        fmt::format(
            "is a symbolic link; {} writes a folder of its own here and would replace the link, so "
            "name the folder itself or another one",
            command));
    return false;
  }
  if (!fs::is_directory(status)) {
    diags.error(where, 0, 0, std::string(kRule),
                fmt::format("is a file, not a folder; {} writes a folder here: remove the file or "
                            "name another folder",
                            command));
    return false;
  }
  const auto listed = read_marker(target);
  std::vector<fs::directory_entry> foreign;
  for (fs::directory_iterator it(target, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (listed && (name == kOutputMarker || listed->count(name))) continue;
    foreign.push_back(*it);
  }
  if (ec) {
    diags.error(where, 0, 0, std::string(kRule),
                fmt::format("cannot read the folder: {}", ec.message()));
    return false;
  }
  if (foreign.empty() || force) return true;
  diags.error(
      where, 0, 0, std::string(kRule),
      fmt::format(
          "refusing to replace this folder: it holds {} {} that shadecheck did not write ({}), and "
          "{} replaces the folder whole; name a new or empty folder, or pass --force to replace it "
          "and everything in it",
          foreign.size(), foreign.size() == 1 ? "entry" : "entries", describe_entries(foreign),
          command));
  return false;
}

std::optional<fs::path> open_output_dir(const fs::path& dir, std::string_view command, bool force,
                                        Diagnostics& diags) {
  if (!may_replace_output_dir(dir, command, force, diags)) return std::nullopt;
  const fs::path target = normalised(dir);
  const fs::path parent = target.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  // What an interrupted run left beside the folder: only staging folders carrying the marker.
  const std::string prefix = "." + target.filename().string() + ".staging-";
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    if (is_own_staging(*it, prefix)) {
      std::error_code remove_ec;
      fs::remove_all(it->path(), remove_ec);
    }
  }
  std::string pattern = (parent / (prefix + "XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    diags.error(dir.string(), 0, 0, "output",
                fmt::format("cannot create the folder here: {}", std::strerror(errno)));
    return std::nullopt;
  }
  const fs::path staging(pattern);
  // The marker comes first, so that a staging folder an interrupted run leaves is known as ours.
  if (!write_file_atomically(staging / kOutputMarker, marker_text(command, true, {}), diags)) {
    fs::remove_all(staging, ec);
    return std::nullopt;
  }
  return staging;
}

void abandon_output_dir(const fs::path& staging) {
  std::error_code ec;
  fs::remove_all(staging, ec);
}

bool abandon_output_dir_from_signal(const char* staging) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int dir = ::open(staging, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir < 0) return errno == ENOENT;
    // Every file but the marker first, so that a folder this cannot remove stays known as ours.
    for (const bool marker_too : {false, true}) {
      alignas(8) char entries[4096];
      ::lseek(dir, 0, SEEK_SET);
      for (long n; (n = ::syscall(SYS_getdents64, dir, entries, sizeof entries)) > 0;) {
        for (long at = 0; at < n;) {
          const auto* entry = reinterpret_cast<const struct dirent64*>(entries + at);
          at += entry->d_reclen;
          const char* name = entry->d_name;
          if (std::strcmp(name, ".") == 0 || std::strcmp(name, "..") == 0) continue;
          if (!marker_too && kOutputMarker == name) continue;
          ::unlinkat(dir, name, 0);
        }
      }
    }
    ::close(dir);
    if (::rmdir(staging) == 0) return true;
  }
  return false;
}

bool commit_output_dir(const fs::path& dir, const fs::path& staging, std::string_view command,
                       bool force, const std::function<bool(const fs::path& staging)>& fill,
                       Diagnostics& diags) {
  const fs::path target = normalised(dir);
  const std::string where = dir.string();
  std::error_code ec;
  const auto abandon = [&] {
    abandon_output_dir(staging);
    return false;
  };
  if (!fill(staging)) return abandon();
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(staging, ec)) {
    if (entry.path().filename().string() != kOutputMarker)
      names.insert(entry.path().filename().string());
  }
  if (ec ||
      !write_file_atomically(staging / kOutputMarker, marker_text(command, true, names), diags))
    return abandon();
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(staging.c_str(), 0777 & ~mask);  // mkdtemp makes it 0700
  // Checked again just before the swap: the folder may have changed during a long run.
  if (!may_replace_output_dir(dir, command, force, diags)) return abandon();
  if (fs::exists(fs::symlink_status(target, ec))) {
    // Linux swaps the two folders in one step; the old one, now at the staging name, then goes.
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) != 0) {
      diags.error(where, 0, 0, "output",
                  fmt::format("cannot replace the folder: {}", std::strerror(errno)));
      return abandon();
    }
    fs::remove_all(staging, ec);
  } else if (::rename(staging.c_str(), target.c_str()) != 0) {
    diags.error(where, 0, 0, "output",
                fmt::format("cannot create the folder: {}", std::strerror(errno)));
    return abandon();
  }
  return true;
}

bool write_output_dir(const fs::path& dir, std::string_view command, bool force,
                      const std::function<bool(const fs::path& staging)>& fill,
                      Diagnostics& diags) {
  const auto staging = open_output_dir(dir, command, force, diags);
  return staging && commit_output_dir(dir, *staging, command, force, fill, diags);
}

bool may_write_files(const fs::path& dir, const std::vector<std::string>& names,
                     std::string_view command, bool force, Diagnostics& diags) {
  if (force) return true;
  const auto listed = read_marker(dir);
  bool ok = true;
  std::error_code ec;
  const fs::path marker = dir / kOutputMarker;
  if (!listed && fs::exists(fs::symlink_status(marker, ec))) {
    diags.error(
        marker.string(), 0, 0, std::string(kRule),
        fmt::format(
            "refusing to overwrite this file: {} keeps its list of the files it wrote here, and "
            "this "
            "file is not one of its lists; remove it, choose another folder, or pass --force",
            command));
    ok = false;
  }
  for (const auto& name : names) {
    const fs::path path = dir / name;
    if (!fs::exists(fs::symlink_status(path, ec)) || (listed && listed->count(name))) continue;
    diags.error(
        path.string(), 0, 0, std::string(kRule),
        fmt::format(
            "refusing to overwrite this file: {} did not write it (it is not listed in {}); remove "
            "it, choose another folder, or pass --force to overwrite it",
            command, marker.string()));
    ok = false;
  }
  return ok;
}

bool record_written_files(const fs::path& dir, const std::vector<std::string>& names,
                          std::string_view command, Diagnostics& diags) {
  std::set<std::string> all = read_marker(dir).value_or(std::set<std::string>{});
  all.insert(names.begin(), names.end());
  return write_file_atomically(dir / kOutputMarker, marker_text(command, false, all), diags);
}

bool is_inside(const fs::path& file, const fs::path& dir) {
  const fs::path f = normalised(file), d = normalised(dir);
  auto fi = f.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++fi) {
    if (fi == f.end() || *fi != *di) return false;
  }
  return fi != f.end();
}

}  // namespace shadecheck
