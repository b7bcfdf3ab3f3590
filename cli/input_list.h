// The shader files a command is given, produced one at a time so that a command over a
// hundred thousand files holds no list of them: files named on the command line, directories
// (searched recursively), @FILE lists (one path a line) and "-" for standard input.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "report/diagnostic.h"

namespace shadecheck::cli {

// The name standard input goes by in diagnostics.
inline constexpr std::string_view kStandardInputName = "<stdin>";

struct InputSelection {
  // Glob patterns (fnmatch, on the file name) of the files a directory contributes besides
  // *.vert and *.frag. Files named outright are taken whatever their name.
  std::vector<std::string> include;
};

class InputList {
 public:
  InputList(std::vector<std::string> arguments, InputSelection selection);
  ~InputList();

  // The next path ("-" for standard input), or nullopt when there are no more. An argument that
  // names nothing usable (a missing path, an unreadable list or directory) adds an error to
  // `diags` and sets input_error(); the others are still produced.
  std::optional<std::string> next(Diagnostics& diags);
  bool input_error() const { return input_error_; }

 private:
  struct Directory;
  std::optional<std::string> next_from_directories(Diagnostics& diags);
  void open_directory(const std::filesystem::path& path, Diagnostics& diags);
  bool selected(const std::filesystem::path& name) const;

  std::vector<std::string> arguments_;
  std::size_t next_argument_ = 0;
  InputSelection selection_;
  std::unique_ptr<std::istream> list_;  // the @FILE being read
  std::string list_name_;
  std::vector<std::unique_ptr<Directory>> directories_;  // the search's path from the root
  std::string root_;                                     // the directory argument being searched
  std::size_t found_under_root_ = 0;
  bool input_error_ = false;
};

}  // namespace shadecheck::cli
