#include "cli/input_list.h"

#include <fnmatch.h>

#include <algorithm>
#include <fstream>

#include <fmt/format.h>

namespace shadecheck::cli {

namespace fs = std::filesystem;

// One directory being searched, in the sorted order of its entries' names, so that the order
// does not depend on the file system's. The names are read a batch at a time, each batch the
// kBatch smallest names after the last one taken, so that a directory of a hundred thousand
// files costs a few more readings of it, not a list of them all.
struct InputList::Directory {
  static constexpr std::size_t kBatch = 4096;

  fs::path path;
  std::vector<std::string> batch;  // sorted
  std::size_t next = 0;
  std::string last;       // the last name taken; empty before the first
  bool complete = false;  // the batch holds every name left

  // Reads the next batch; false with the reason in `error` when the directory cannot be read.
  bool refill(std::error_code& error) {
    std::vector<std::string> heap;  // a max-heap of the smallest names after `last`
    for (fs::directory_iterator it(path, error), end; !error && it != end; it.increment(error)) {
      std::string name = it->path().filename().string();
      if (!last.empty() && name <= last) continue;
      if (heap.size() == kBatch) {
        if (name >= heap.front()) continue;
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = std::move(name);
      } else {
        heap.push_back(std::move(name));
      }
      std::push_heap(heap.begin(), heap.end());
    }
    if (error) return false;
    complete = heap.size() < kBatch;
    std::sort_heap(heap.begin(), heap.end());
    batch = std::move(heap);
    next = 0;
    return true;
  }

  bool exhausted() const { return next == batch.size() && complete; }
};

InputList::InputList(std::vector<std::string> arguments, InputSelection selection)
    : arguments_(std::move(arguments)), selection_(std::move(selection)) {}

InputList::~InputList() = default;

bool InputList::selected(const fs::path& name) const {
  const auto ext = name.extension();
  if (ext == ".vert" || ext == ".frag") return true;
  const std::string file = name.filename().string();
  return std::any_of(
      selection_.include.begin(), selection_.include.end(),
      [&](const std::string& glob) { return ::fnmatch(glob.c_str(), file.c_str(), 0) == 0; });
}

void InputList::open_directory(const fs::path& path, Diagnostics& diags) {
  auto dir = std::make_unique<Directory>();
  dir->path = path;
  std::error_code ec;
  if (!dir->refill(ec)) {
    diags.error(path.string(), 0, 0, "input",
                fmt::format("cannot read the directory: {}", ec.message()));
    input_error_ = true;
    return;
  }
  directories_.push_back(std::move(dir));
}

std::optional<std::string> InputList::next_from_directories(Diagnostics& diags) {
  while (!directories_.empty()) {
    Directory& dir = *directories_.back();
    if (dir.next == dir.batch.size() && !dir.complete) {
      std::error_code ec;
      if (!dir.refill(ec)) {
        diags.error(dir.path.string(), 0, 0, "input",
                    fmt::format("cannot read the directory: {}", ec.message()));
        input_error_ = true;
        dir.batch.clear();
        dir.next = 0;
        dir.complete = true;
      }
      continue;
    }
    if (dir.exhausted()) {
      directories_.pop_back();
      if (directories_.empty() && found_under_root_ == 0) {
        // A directory that holds no shader is most often the wrong directory: say so rather
        // than pass with nothing checked.
        diags.error(root_, 0, 0, "input",
                    "no shader files (*.vert, *.frag, or --include GLOB) in this directory");
        input_error_ = true;
      }
      continue;
    }
    dir.last = dir.batch[dir.next++];
    const fs::path path = dir.path / dir.last;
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
