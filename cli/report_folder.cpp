#include "cli/report_folder.h"

#include <fstream>
#include <iostream>
#include <iterator>

#include <fmt/format.h>

#include "report/output_dir.h"
#include "report/render.h"

namespace shadecheck::cli {

bool report_folder_allowed(const std::string& report, std::string_view command, bool force,
                           const std::vector<std::pair<std::string_view, std::string>>& files) {
  if (report.empty()) return true;
  Diagnostics output;
  for (const auto& [option, file] : files) {
    if (file.empty() || !is_inside(file, report)) continue;
    output.error(
        file, 0, 0, "usage",
        fmt::format(
            "{} names a file inside the --report folder, which the report replaces whole; name a "
            "file outside it (the report holds its own results.json)",
            option));
  }
  may_replace_output_dir(report, command, force, output);
  render_text(output, std::cerr);
  return !output.has_errors();
}

namespace {

// A word is left bare when the shell would read it back unchanged, and single-quoted otherwise.
std::string shell_word(const std::string& word) {
  const bool bare = !word.empty() && word.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789-_./=:,+@%") == std::string::npos;
  if (bare) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

PageContext page_context() {
  PageContext context;
  context.version = std::string("shadecheck ") + SHADECHECK_VERSION;
  // Linux keeps the arguments, NUL-separated, where any part of the process can read them.
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t start = 0;
  while (start < raw.size()) {
    const auto end = raw.find('\0', start);
    const std::string word = raw.substr(start, end == std::string::npos ? end : end - start);
    if (!context.command_line.empty()) context.command_line += ' ';
    context.command_line += shell_word(word);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return context;
}

}  // namespace shadecheck::cli
