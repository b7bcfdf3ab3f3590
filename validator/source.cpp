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

namespace {

// Each line of the source's own file, one run a line: the origin of a text not yet moved.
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

// The run holding `offset`, and the offset's file, line and column by it.
struct Place {
  std::string file;
  int line = 0;
  int column = 0;
};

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

std::vector<std::size_t> line_starts(const std::string& text) {
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') starts.push_back(i + 1);
  }
  return starts;
}

}  // namespace

void map_to_origin(const SourceFile& source, Diagnostics& diags) {
  if (!source.origin) return;
  const auto starts = line_starts(source.text);
  const SourceOrigin& origin = *source.origin;
  for (auto& d : diags.items()) {
    if (d.file != source.path) continue;
    if (d.line <= 0 || static_cast<std::size_t>(d.line) > starts.size()) {
      d.file = origin.files.empty() ? d.file : origin.files[origin.start.file];
      d.line = origin.start.line;
      d.column = origin.start.column;
      continue;
    }
    const std::size_t start = starts[static_cast<std::size_t>(d.line) - 1];
    const std::size_t line_end =
        static_cast<std::size_t>(d.line) < starts.size() ? starts[d.line] : source.text.size();
    const std::size_t offset = std::min(start + static_cast<std::size_t>(std::max(d.column, 1) - 1),
                                        std::max(start, line_end > start ? line_end - 1 : start));
    const Place place = place_of(origin, d.column > 0 ? offset : start);
    d.file = place.file;
    d.line = place.line;
    d.column = d.column > 0 ? place.column : 0;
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

namespace shadecheck::validator {

namespace {

namespace fs = std::filesystem;

// A line of GLSL read as the preprocessor does: a directive is '#' first on a line that does
// not start inside a block comment.
struct Directive {
  std::string_view name;  // "include", "extension", "version"; empty for a line of code
  std::string_view rest;  // after the name
  std::size_t hash = 0;   // the '#''s offset in the line
};

Directive directive_of(std::string_view line, bool in_comment) {
  if (in_comment) return {};
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string_view::npos || line[i] != '#') return {};
  const std::size_t hash = i;
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string_view::npos) return {};
  std::size_t end = i;
  while (end < line.size() && (std::isalnum(static_cast<unsigned char>(line[end])))) ++end;
  return {line.substr(i, end - i), line.substr(end), hash};
}

// Whether the line holds anything outside comments; updates `in_comment` past its end.
bool has_code(std::string_view line, bool& in_comment) {
  bool code = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (in_comment) {
      if (line.substr(i, 2) == "*/") {
        in_comment = false;
        ++i;
      }
    } else if (line.substr(i, 2) == "//") {
      break;
    } else if (line.substr(i, 2) == "/*") {
      in_comment = true;
      ++i;
    } else if (line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != '\n') {
      code = true;
    }
  }
  return code;
}

std::string_view trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

class Expansion {
 public:
  Expansion(const PreprocessOptions& options, Diagnostics& diags)
      : options_(options), diags_(diags) {}

  // Appends `text` (with `origin`) expanded; `dir` is where its quoted includes are looked up
  // first. False once an error is reported.
  bool expand(const std::string& text, const SourceOrigin& origin, const fs::path& dir,
              std::vector<std::string>& stack, bool top);

  std::string text;
  SourceOrigin origin;

 private:
  void copy(const std::string& from, const SourceOrigin& from_origin, std::size_t begin,
            std::size_t end);
  void put_macros();
  bool include(std::string_view rest, const Place& at, const fs::path& dir,
               std::vector<std::string>& stack);
  bool fail(const Place& at, std::string message) {
    diags_.error(at.file, at.line, at.column, "input", std::move(message));
    return false;
  }

  std::uint32_t file_index(const std::string& name) {
    for (std::size_t i = 0; i < origin.files.size(); ++i) {
      if (origin.files[i] == name) return static_cast<std::uint32_t>(i);
    }
    origin.files.push_back(name);
    return static_cast<std::uint32_t>(origin.files.size() - 1);
  }

  const PreprocessOptions& options_;
  Diagnostics& diags_;
  bool enabled_ = false;  // GL_GOOGLE_include_directive
  bool macros_put_ = false;
};

void Expansion::copy(const std::string& from, const SourceOrigin& from_origin, std::size_t begin,
                     std::size_t end) {
  if (begin >= end) return;
  auto run =
      std::upper_bound(from_origin.runs.begin(), from_origin.runs.end(), begin,
                       [](std::size_t o, const SourceOrigin::Run& r) { return o < r.offset; });
  if (run != from_origin.runs.begin()) --run;
  for (; run != from_origin.runs.end() && run->offset < end; ++run) {
    const std::size_t start = std::max(run->offset, begin);
    SourceOrigin::Run out = *run;
    out.offset = text.size() + (start - begin);
    out.file = file_index(from_origin.files[run->file]);
    if (out.line != 0) out.column += static_cast<int>(start - run->offset);
    origin.runs.push_back(out);
  }
  text.append(from, begin, end - begin);
}

void Expansion::put_macros() {
  macros_put_ = true;
  for (const auto& macro : options_.macros) {
    origin.runs.push_back({text.size(), file_index("<command line>"), 0, 0});
    text += macro.define ? "#define " + macro.name + " " + macro.value + "\n"
                         : "#undef " + macro.name + "\n";
  }
}

bool Expansion::include(std::string_view rest, const Place& at, const fs::path& dir,
                        std::vector<std::string>& stack) {
  const std::string_view spec = trimmed(rest);
  const bool quoted = spec.size() >= 2 && spec.front() == '"' && spec.back() == '"';
  const bool angled = spec.size() >= 2 && spec.front() == '<' && spec.back() == '>';
  if (!quoted && !angled) return fail(at, "#include takes a file name in quotes or angle brackets");
  if (!enabled_)
    return fail(at, "#include needs '#extension GL_GOOGLE_include_directive : enable' before it");
  const std::string name(spec.substr(1, spec.size() - 2));
  if (stack.size() > static_cast<std::size_t>(kMaxIncludeDepth))
    return fail(at,
                fmt::format("#include \"{}\" nests deeper than {} files", name, kMaxIncludeDepth));
  std::vector<fs::path> candidates;
  if (quoted) candidates.push_back(dir / name);
  for (const auto& folder : options_.include_dirs) candidates.push_back(fs::path(folder) / name);
  std::optional<fs::path> found;
  for (const auto& candidate : candidates) {
    std::error_code ec;
    if (fs::exists(candidate, ec)) {
      found = candidate.lexically_normal();
      break;
    }
  }
  if (!found) {
    return fail(at,
                fmt::format("cannot find the included file \"{}\" ({})", name,
                            quoted ? fmt::format("beside {} or in {} -I folder{}", at.file,
                                                 options_.include_dirs.size(),
                                                 options_.include_dirs.size() == 1 ? "" : "s")
                                   : fmt::format("in {} -I folder{}", options_.include_dirs.size(),
                                                 options_.include_dirs.size() == 1 ? "" : "s")));
  }
  std::error_code ec;
  const std::string key = fs::weakly_canonical(*found, ec).string();
  if (std::find(stack.begin(), stack.end(), key) != stack.end())
    return fail(at, fmt::format("#include \"{}\" is a cycle: {} includes itself through this "
                                "directive",
                                name, found->string()));
  Diagnostics problems;
  auto included = load_source(found->string(), Stage::Vertex, problems);
  if (!included) {
    const std::string why =
        problems.items().empty() ? std::string("cannot be read") : problems.items()[0].message;
    return fail(at, fmt::format("cannot include \"{}\": {}", found->string(), why));
  }
  stack.push_back(key);
  const bool ok =
      expand(included->text, identity_origin(*included), found->parent_path(), stack, false);
  stack.pop_back();
  if (ok && !text.empty() && text.back() != '\n') {
    origin.runs.push_back({text.size(), file_index(found->string()), 0, 0});
    text += '\n';
  }
  return ok;
}

bool Expansion::expand(const std::string& from, const SourceOrigin& from_origin,
                       const fs::path& dir, std::vector<std::string>& stack, bool top) {
  bool in_comment = false;
  for (std::size_t begin = 0; begin < from.size();) {
    std::size_t end = from.find('\n', begin);
    end = end == std::string::npos ? from.size() : end + 1;
    const std::string_view line(from.data() + begin, end - begin);
    const Directive directive = directive_of(line, in_comment);
    bool comment_state = in_comment;
    const bool code = has_code(line, comment_state);
    if (top && !macros_put_ && code && directive.name != "version") put_macros();
    const Place at = place_of(from_origin, begin + directive.hash);
    if (directive.name == "include") {
      if (!include(directive.rest, at, dir, stack)) return false;
    } else if (directive.name == "extension" &&
               trimmed(directive.rest).starts_with("GL_GOOGLE_include_directive")) {
      // glslang's ES 1.00 front end does not know the extension: the line stays, blank.
      enabled_ = true;
      copy(from, from_origin, end - 1, end);
      if (from[end - 1] != '\n') text += '\n';
    } else {
      copy(from, from_origin, begin, end);
    }
    in_comment = comment_state;
    if (top && !macros_put_ && directive.name == "version") {
      if (!text.empty() && text.back() != '\n') text += '\n';
      put_macros();
    }
    if (text.size() > kMaxSourceBytes) {
      return fail(at, fmt::format("the shader with its included files is over the limit of {} "
                                  "bytes",
                                  kMaxSourceBytes));
    }
    begin = end;
  }
  if (top && !macros_put_) put_macros();
  return true;
}

}  // namespace

bool preprocess(SourceFile& source, const PreprocessOptions& options, Diagnostics& diags) {
  if (options.macros.empty() && source.text.find("#") == std::string::npos) return true;
  if (options.macros.empty() && source.text.find("include") == std::string::npos) return true;
  const SourceOrigin own = source.origin ? *source.origin : identity_origin(source);
  Expansion expansion(options, diags);
  // The including file's folder: a shader found in a JavaScript file includes beside it.
  const fs::path dir = fs::path(own.files.empty() ? source.path : own.files[0]).parent_path();
  std::vector<std::string> stack;
  std::error_code ec;
  stack.push_back(
      fs::weakly_canonical(own.files.empty() ? source.path : own.files[0], ec).string());
  if (!expansion.expand(source.text, own, dir, stack, true)) return false;
  expansion.origin.start = own.start;
  expansion.origin.start.file = 0;
  if (!own.files.empty()) {
    const auto at = std::find(expansion.origin.files.begin(), expansion.origin.files.end(),
                              own.files[own.start.file]);
    expansion.origin.start.file = static_cast<std::uint32_t>(at - expansion.origin.files.begin());
    if (at == expansion.origin.files.end())
      expansion.origin.files.push_back(own.files[own.start.file]);
  }
  source.text = std::move(expansion.text);
  source.origin = std::make_shared<const SourceOrigin>(std::move(expansion.origin));
  return true;
}

}  // namespace shadecheck::validator
