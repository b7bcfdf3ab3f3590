#include "validator/source.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <system_error>

#include <fmt/format.h>

#include "report/file_kind.h"
#include "report/utf8.h"

namespace shadecheck::validator {

std::string_view to_string(Stage stage) { return stage == Stage::Vertex ? "vertex" : "fragment"; }

std::optional<Stage> stage_from_name(std::string_view name) {
  if (name == "vert" || name == "vertex") return Stage::Vertex;
  if (name == "frag" || name == "fragment") return Stage::Fragment;
  return std::nullopt;
}

std::optional<Stage> stage_from_path(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext.size() < 2) return std::nullopt;
  return stage_from_name(std::string_view(ext).substr(1));
}

namespace {

std::pair<int, int> line_column_of(const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace

bool check_source_text(const std::string& path, const std::string& text, Diagnostics& diags) {
  if (text.empty()) {
    diags.error(path, 0, 0, "input", "file is empty: there is no shader to check");
    return false;
  }
  if (text.size() > kMaxSourceBytes) {
    diags.error(path, 0, 0, "input",
                fmt::format("file is {} bytes, over the limit of {} bytes for a shader",
                            text.size(), kMaxSourceBytes));
    return false;
  }
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    const auto [line, column] = line_column_of(text, nul);
    diags.error(path, line, column, "input", "file contains a NUL byte: not a text shader");
    return false;
  }
  // Unicode's Table 3-7 (report/utf8.h): no overlong forms, surrogates, code points above
  // U+10FFFF, stray continuation bytes or truncated sequences.
  if (const auto bad = first_invalid_utf8(text); bad != std::string::npos) {
    const auto [line, column] = line_column_of(text, bad);
    diags.error(path, line, column, "input", "file is not valid UTF-8");
    return false;
  }
  return true;
}

std::optional<SourceFile> load_source(const std::string& path, std::optional<Stage> forced_stage,
                                      Diagnostics& diags) {
  std::error_code ec;
  const std::filesystem::path p(path);
  const auto status = std::filesystem::status(p, ec);
  if (ec || !std::filesystem::exists(status)) {
    diags.error(path, 0, 0, "input", "no such file");
    return std::nullopt;
  }
  if (std::filesystem::is_directory(status)) {
    diags.error(path, 0, 0, "input", "is a directory, not a shader file");
    return std::nullopt;
  }
  if (!std::filesystem::is_regular_file(status)) {
    diags.error(path, 0, 0, "input", not_regular_file_reason(status));
    return std::nullopt;
  }
  const auto size = std::filesystem::file_size(p, ec);
  if (!ec && size > kMaxSourceBytes) {
    diags.error(path, 0, 0, "input",
                fmt::format("file is {} bytes, over the limit of {} bytes for a shader", size,
                            kMaxSourceBytes));
    return std::nullopt;
  }
  const auto stage = forced_stage ? forced_stage : stage_from_path(p);
  if (!stage) {
    diags.error(
        path, 0, 0, "input",
        "cannot tell the shader stage from the extension: use .vert or .frag, or -S vert|frag");
    return std::nullopt;
  }
  // O_NONBLOCK, and the kind checked again on what was opened: a path swapped for a FIFO after
  // the check above must not block the read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  struct stat opened {};
  if (fd < 0 || ::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
    if (fd >= 0) ::close(fd);
    diags.error(path, 0, 0, "input", "cannot be opened for reading as a regular file");
    return std::nullopt;
  }
  // Read with read(2) into a string of the file's size: reading through an ifstream's stream
  // iterators cost a sixth of a whole lint.
  std::string text;
  text.resize(std::min<std::size_t>(static_cast<std::size_t>(opened.st_size), kMaxSourceBytes) + 1);
  std::size_t done = 0;
  while (true) {
    // A file that grew since fstat is read on, to one byte past the limit.
    if (done == text.size() && text.size() <= kMaxSourceBytes)
      text.resize(std::min(2 * text.size(), kMaxSourceBytes + 1));
    if (done == text.size()) break;
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(done);
  if (!check_source_text(path, text, diags)) return std::nullopt;
  return SourceFile{path, std::move(text), *stage};
}

}  // namespace shadecheck::validator
