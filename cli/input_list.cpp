#include "cli/input_list.h"

#include <fnmatch.h>

#include <algorithm>
#include <fstream>

#include <fmt/format.h>

namespace shadecheck::cli {

namespace fs = std::filesystem;

// One directory being searched: its entries, sorted, so that the order does not depend on the
// file system's.
struct InputList::Directory {
  std::vector<fs::path> entries;
  std::size_t next = 0;
};

InputList::InputList(std::vector<std::string> arguments, InputSelection selection)
    : arguments_(std::move(arguments)), selection_(std::move(selection)) {}

InputList::~InputList() = default;

bool InputList::selected(const fs::path& name) const {
  const auto ext = name.extension();
  if (ext == ".vert" || ext == ".frag") return true;
  const std::string file = name.filename().string();
  return std::any_of(selection_.include.begin(), selection_.include.end(),
                     [&](const std::string& glob) { return ::fnmatch(glob.c_str(), file.c_str(), 0) == 0; });
}

void InputList::open_directory(const fs::path& path, Diagnostics& diags) {
  auto dir = std::make_unique<Directory>();
  std::error_code ec;
  for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
    dir->entries.push_back(it->path());
  }
  if (ec) {
    diags.error(path.string(), 0, 0, "input", fmt::format("cannot read the directory: {}", ec.message()));
    input_error_ = true;
    return;
  }
  std::sort(dir->entries.begin(), dir->entries.end());
  directories_.push_back(std::move(dir));
}

std::optional<std::string> InputList::next_from_directories(Diagnostics& diags) {
  while (!directories_.empty()) {
    Directory& dir = *directories_.back();
    if (dir.next == dir.entries.size()) {
      directories_.pop_back();
      if (directories_.empty() && found_under_root_ == 0) {
        // A directory that holds no shader is most often the wrong directory: say so rather
        // than pass with nothing checked.
        diags.error(root_, 0, 0, "input", "no shader files (*.vert, *.frag, or --include GLOB) in this directory");
        input_error_ = true;
      }
      continue;
    }
    const fs::path& path = dir.entries[dir.next++];
    std::error_code ec;
    // A link to a directory is not followed, so that a link cycle cannot make the search endless.
    const auto status = fs::symlink_status(path, ec);
    if (ec) continue;
    if (fs::is_directory(status)) {
      open_directory(path, diags);
    } else if (selected(path)) {
      ++found_under_root_;
      return path.string();
    }
  }
  return std::nullopt;
}

std::optional<std::string> InputList::next(Diagnostics& diags) {
  while (true) {
    if (auto found = next_from_directories(diags)) return found;
    std::string argument;
    if (list_) {
      if (!std::getline(*list_, argument)) {
        if (list_->bad()) {
          diags.error(list_name_, 0, 0, "input", "cannot read the file list to its end");
          input_error_ = true;
        }
        list_.reset();
        continue;
      }
      if (!argument.empty() && argument.back() == '\r') argument.pop_back();
      if (argument.empty()) continue;
    } else if (next_argument_ < arguments_.size()) {
      argument = arguments_[next_argument_++];
      if (argument.size() > 1 && argument.front() == '@') {
        list_name_ = argument.substr(1);
        auto in = std::make_unique<std::ifstream>(list_name_);
        if (!*in) {
          diags.error(list_name_, 0, 0, "input", "cannot open the file list");
          input_error_ = true;
          continue;
        }
        list_ = std::move(in);
        continue;
      }
    } else {
      return std::nullopt;
    }
    if (argument == "-") return argument;
    std::error_code ec;
    if (fs::is_directory(argument, ec)) {
      root_ = argument;
      found_under_root_ = 0;
      open_directory(argument, diags);
      continue;
    }
    // Anything else is a file, checked (and refused with its reason) where it is read.
    return argument;
  }
}

}  // namespace shadecheck::cli
