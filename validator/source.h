// Loading a shader file safely: every way a file can be unusable becomes a diagnostic.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/diagnostic.h"

namespace shadecheck::validator {

enum class Stage { Vertex, Fragment };

std::string_view to_string(Stage stage);

// Documented limit (docs/limits.md): larger inputs are refused before any parsing.
inline constexpr std::size_t kMaxSourceBytes = 1 << 20;

// Where the bytes of a shader's text were written when that is not line for line in its own
// file: the JavaScript or HTML file it was found in, the files #include brought in, the -D
// options. A run is a stretch of the text whose bytes stand one after another on one line.
struct SourceOrigin {
  struct Run {
    std::size_t offset = 0;  // into the text
    std::uint32_t file = 0;  // into files
    int line = 0;            // 1-based; 0 for text of no file's (the command line's)
    int column = 0;          // of the run's first byte, 1-based
  };
  struct Start {
    std::uint32_t file = 0;
    int line = 0;  // 0: a diagnostic about the whole text names the file alone
    int column = 0;
  };
  std::vector<std::string> files;
  std::vector<Run> runs;  // by offset; the first starts at 0
  Start start;            // where a diagnostic about the whole text (no line) points
};

struct SourceFile {
  SourceFile() = default;
  SourceFile(std::string path_, std::string text_, Stage stage_,
             std::shared_ptr<const SourceOrigin> origin_ = nullptr)
      : path(std::move(path_)), text(std::move(text_)), stage(stage_), origin(std::move(origin_)) {}

  std::string path;  // as the user named it; diagnostics use it verbatim
  std::string text;
  Stage stage = Stage::Vertex;
  std::shared_ptr<const SourceOrigin> origin;  // null: the text is the file's, line for line
};

// Moves the diagnostics `source` produced (those naming source.path) to where their text was
// written, by source.origin; one with no line to the origin's start. Nothing changes when
// there is no origin.
void map_to_origin(const SourceFile& source, Diagnostics& diags);

// The preprocessor options of glslangValidator: -D NAME[=VALUE] and -U NAME in the order given,
// and the -I folders #include "file" searches after the including file's own folder.
struct MacroOption {
  bool define = true;
  std::string name;
  std::string value;  // -D NAME alone defines NAME as 1
};
struct PreprocessOptions {
  std::vector<MacroOption> macros;
  std::vector<std::string> include_dirs;
  // Under the WebGL targets, which browsers implement without #include: each directive read is
  // an error (rule webgl-include), and the file is still included so that its text is checked.
  bool include_refused = false;
  bool empty() const { return macros.empty() && include_dirs.empty(); }
};

// The deepest #include nesting accepted; deeper is refused as an input error.
inline constexpr int kMaxIncludeDepth = 32;

// Parses "NAME" or "NAME=VALUE" as -D gives it; nullopt when NAME is not an identifier.
std::optional<MacroOption> parse_define(std::string_view option);

// Applies the -D and -U options (as #define and #undef lines after #version) and expands
// #include "file" and #include <file> as GL_GOOGLE_include_directive does: a quoted name is
// looked up beside the including file, then in the -I folders; an angled one in the -I folders
// only. The directive needs `#extension GL_GOOGLE_include_directive : enable` (or require)
// before it. The text's origin maps every line back to its file. A missing, unreadable or
// unusable file, a cycle, or nesting deeper than kMaxIncludeDepth is an input error at the
// directive, and false is returned with the source unchanged.
bool preprocess(SourceFile& source, const PreprocessOptions& options, Diagnostics& diags);

// Stage from the extension (.vert / .frag); nullopt when it cannot be told.
std::optional<Stage> stage_from_path(const std::filesystem::path& path);
std::optional<Stage> stage_from_name(std::string_view name);  // "vert", "frag"

// Reads and checks a file: it exists, is a regular file, is within kMaxSourceBytes, has no NUL
// bytes and is valid UTF-8. Problems are errors with rule "input"; the caller exits 2.
std::optional<SourceFile> load_source(const std::string& path, std::optional<Stage> forced_stage,
                                      Diagnostics& diags);

// The bytes of the regular file at `path`, at most max_bytes + 1 of them (one past the limit,
// so that the caller can tell a file over it), or nullopt after an "input" error when it cannot
// be opened as a regular file. It is opened O_NONBLOCK and its kind checked on what was opened,
// so that a path swapped for a FIFO after the caller's checks does not block the read.
std::optional<std::string> read_regular_file(const std::string& path, std::size_t max_bytes,
                                             Diagnostics& diags);

// Same checks for text already in memory (fuzzers and tests use this).
bool check_source_text(const std::string& path, const std::string& text, Diagnostics& diags);

}  // namespace shadecheck::validator
