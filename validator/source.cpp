#include "validator/source.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <system_error>

#include <fmt/format.h>

#include "report/file_kind.h"
#include "report/utf8.h"
#include "validator/origin.h"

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
  auto text = read_regular_file(path, kMaxSourceBytes, diags);
  if (!text) return std::nullopt;
  if (!check_source_text(path, *text, diags)) return std::nullopt;
  return SourceFile{path, std::move(*text), *stage};
}

std::optional<std::string> read_regular_file(const std::string& path, std::size_t max_bytes,
                                             Diagnostics& diags) {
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
  text.resize(std::min<std::size_t>(static_cast<std::size_t>(opened.st_size), max_bytes) + 1);
  std::size_t done = 0;
  while (true) {
    // A file that grew since fstat is read on, to one byte past the limit.
    if (done == text.size() && text.size() <= max_bytes)
      text.resize(std::min(2 * text.size(), max_bytes + 1));
    if (done == text.size()) break;
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(done);
  return text;
}

}  // namespace shadecheck::validator

namespace shadecheck::validator {

SourceOrigin identity_origin(const SourceFile& source) {
  SourceOrigin origin;
  origin.files.push_back(source.path);
  int line = 1;
  origin.runs.push_back({0, 0, 1, 1});
  for (std::size_t i = 0; i < source.text.size(); ++i) {
    if (source.text[i] == '\n' && i + 1 < source.text.size())
      origin.runs.push_back({i + 1, 0, ++line, 1});
  }
  return origin;
}

Place place_of(const SourceOrigin& origin, std::size_t offset) {
  if (origin.runs.empty()) return {};
  auto next =
      std::upper_bound(origin.runs.begin(), origin.runs.end(), offset,
                       [](std::size_t o, const SourceOrigin::Run& run) { return o < run.offset; });
  const auto& run = next == origin.runs.begin() ? origin.runs.front() : *(next - 1);
  const std::string& file = origin.files[run.file];
  if (run.line == 0) return {file, 0, 0};
  return {file, run.line, run.column + static_cast<int>(offset - std::min(offset, run.offset))};
}

namespace {

std::vector<std::size_t> line_starts(const std::string& text) {
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') starts.push_back(i + 1);
  }
  return starts;
}

}  // namespace

namespace {

// The offset of `line`:`column` in the text, held to that line; nullopt for a line not in it.
std::optional<std::size_t> offset_of(const std::string& text,
                                     const std::vector<std::size_t>& starts, int line, int column) {
  if (line <= 0 || static_cast<std::size_t>(line) > starts.size()) return std::nullopt;
  const std::size_t start = starts[static_cast<std::size_t>(line) - 1];
  const std::size_t line_end =
      static_cast<std::size_t>(line) < starts.size() ? starts[line] : text.size();
  return std::min(start + static_cast<std::size_t>(std::max(column, 1) - 1),
                  std::max(start, line_end > start ? line_end - 1 : start));
}

}  // namespace

void map_to_origin(const SourceFile& source, Diagnostics& diags) {
  if (!source.origin) return;
  const auto starts = line_starts(source.text);
  const SourceOrigin& origin = *source.origin;
  for (auto& d : diags.items()) {
    if (d.file != source.path) continue;
    const auto offset = offset_of(source.text, starts, d.line, d.column);
    if (!offset) {
      d.file = origin.files.empty() ? d.file : origin.files[origin.start.file];
      d.line = origin.start.line;
      d.column = origin.start.column;
      d.end_line = d.end_column = 0;
      continue;
    }
    const Place place =
        place_of(origin, d.column > 0 ? *offset : starts[static_cast<std::size_t>(d.line) - 1]);
    // The range's end is the place of its last byte, one column on; a range whose ends were
    // written in different files or lines of a JavaScript file keeps only its start.
    std::optional<Place> end;
    if (d.column > 0 && d.end_line > 0 && d.end_column > 1) {
      if (const auto last = offset_of(source.text, starts, d.end_line, d.end_column - 1)) {
        end = place_of(origin, *last);
        if (end->file != place.file || end->line == 0 ||
            (end->line == place.line && end->column < place.column))
          end.reset();
      }
    }
    d.file = place.file;
    d.line = place.line;
    d.column = d.column > 0 ? place.column : 0;
    d.end_line = end ? end->line : 0;
    d.end_column = end ? end->column + 1 : 0;
  }
}

std::optional<MacroOption> parse_define(std::string_view option) {
  MacroOption macro;
  const auto equals = option.find('=');
  macro.name = std::string(option.substr(0, equals));
  macro.value = equals == std::string_view::npos ? "1" : std::string(option.substr(equals + 1));
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (macro.name.empty() || std::isdigit(static_cast<unsigned char>(macro.name[0])) ||
      !std::all_of(macro.name.begin(), macro.name.end(), word) ||
      macro.value.find_first_of("\r\n") != std::string::npos)
    return std::nullopt;
  return macro;
}

}  // namespace shadecheck::validator
