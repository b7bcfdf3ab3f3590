#include <algorithm>
#include <cctype>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "validator/conditionals.h"
#include "validator/origin.h"
#include "validator/source.h"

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
  Expansion(const PreprocessOptions& options, Stage stage, Diagnostics& diags)
      : options_(options), diags_(diags) {
    // The macros glslang defines for an ES shader, then the command line's, in its order.
    conditions_.define("GL_ES", "1");
    conditions_.define("__VERSION__", "100");
    if (stage == Stage::Fragment) conditions_.define("GL_FRAGMENT_PRECISION_HIGH", "1");
    for (const auto& macro : options_.macros) {
      if (macro.define)
        conditions_.define(macro.name, macro.value);
      else
        conditions_.undefine(macro.name);
    }
  }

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
  ConditionalGroups conditions_;  // which lines the preprocessor reads
  // The directive that read each included file on the stack, and the file as it was found.
  struct Entry {
    Place at;
    std::string name;
    std::string path;
  };
  std::vector<Entry> entered_;
  std::set<std::tuple<std::string, int, int>> refused_;  // the #include directives refused
  bool enabled_ = false;                                 // GL_GOOGLE_include_directive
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
  // Once a directive, though a file included again reads it again.
  if (options_.include_refused && refused_.insert({at.file, at.line, at.column}).second) {
    diags_.error(at.file, at.line, at.column, "webgl-include",
                 "#include is not part of WebGL: a browser refuses it (expand it when the page is "
                 "built, and lint with --allow-include)");
  }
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
  // A file may include itself again, as glslang allows: an include guard makes the second
  // reading empty. Without one the nesting grows until the limit, and the error then names
  // the directive where a file first came round again.
  if (stack.size() > static_cast<std::size_t>(kMaxIncludeDepth)) {
    for (std::size_t i = 1; i < stack.size(); ++i) {
      if (std::find(stack.begin(), stack.begin() + static_cast<std::ptrdiff_t>(i), stack[i]) ==
          stack.begin() + static_cast<std::ptrdiff_t>(i))
        continue;
      const Entry& again = entered_[i - 1];
      return fail(again.at, fmt::format("#include \"{}\" is a cycle: {} includes itself "
                                        "through this directive, and no include guard stops it",
                                        again.name, again.path));
    }
    return fail(at,
                fmt::format("#include \"{}\" nests deeper than {} files", name, kMaxIncludeDepth));
  }
  Diagnostics problems;
  auto included = load_source(found->string(), Stage::Vertex, problems);
  if (!included) {
    const std::string why =
        problems.items().empty() ? std::string("cannot be read") : problems.items()[0].message;
    return fail(at, fmt::format("cannot include \"{}\": {}", found->string(), why));
  }
  stack.push_back(key);
  entered_.push_back({at, name, found->string()});
  const bool ok =
      expand(included->text, identity_origin(*included), found->parent_path(), stack, false);
  stack.pop_back();
  entered_.pop_back();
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
    // Only the lines the preprocessor reads are acted on: an #include in a group that is not
    // taken (under #if 0, or behind an include guard already defined) stays as written, and
    // glslang skips it as it skips the rest of the group.
    const bool read = conditions_.active();
    if (!directive.name.empty()) conditions_.directive(directive.name, directive.rest);
    if (read && directive.name == "version") {
      const auto number = trimmed(directive.rest);
      conditions_.define("__VERSION__", std::string(number.substr(0, number.find_first_of(" \t"))));
    }
    if (read && directive.name == "include") {
      if (!include(directive.rest, at, dir, stack)) return false;
    } else if (read && directive.name == "extension" &&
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
  Expansion expansion(options, source.stage, diags);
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
