// Rendering the one diagnostic type. Each format is written here once.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "report/diagnostic.h"

namespace shadecheck {

// "path:line:column: error: message [rule-id]", one per line; parts that are unknown are left out.
// Bytes that are not valid UTF-8, and control characters but tab, are written as \xNN. With
// `colour`, the place and message are bold and the severity in its colour (ANSI escapes, as
// clang writes on a terminal).
std::string format_diagnostic(const Diagnostic& d, bool colour = false);
void render_text(const Diagnostics& diags, std::ostream& out, bool colour = false);

// The text a diagnostic's file holds, for the source lines under it; nullopt when there is
// none to show (no such file, standard input already consumed, a file over the limit).
class SourceTexts {
 public:
  using Reader = std::function<std::optional<std::string>(const std::string& file)>;
  explicit SourceTexts(Reader reader) : reader_(std::move(reader)) {}
  // Reads files from disk, up to `max_bytes` each.
  static SourceTexts from_disk(std::size_t max_bytes);
  // `name`'s text is `text` (standard input's), whatever is on disk.
  void add(const std::string& name, std::string text);
  const std::string* find(const std::string& file);

 private:
  Reader reader_;
  std::map<std::string, std::optional<std::string>> known_;  // the files read so far
};

// As clang and Tint do: the line a diagnostic points at, then a caret under its column and
// tildes under the rest of the word there:
//    15 |   float nDotL = dot(u_LightDirection, normal);
//       |                 ^~~
// Empty when the diagnostic has no line, or the line is not in `text`. A line too long to read
// is cut to the part around the column.
// With `colour` the caret and tildes are green.
std::string source_excerpt(const Diagnostic& d, std::string_view text, bool colour = false);
// Each diagnostic, then its source_excerpt when `sources` knows its file.
void render_text(const Diagnostics& diags, std::ostream& out, SourceTexts& sources,
                 bool colour = false);

// "3 files checked: 1 error, 2 warnings"
std::string summary_line(int files, const Diagnostics& diags);
std::string summary_line(int files, int errors, int warnings);

// Diagnostics' strings are valid UTF-8 (renderable()), so the document dumps with the default
// strict handler; dump_json is the net for strings that come from elsewhere.
nlohmann::json to_json(const Diagnostic& d);
// {"diagnostics": [...], "summary": {"files": N, "errors": E, "warnings": W}}
nlohmann::json to_json(const Diagnostics& diags, int files);

// `document` dumped with `indent`; a string that is not valid UTF-8 has U+FFFD for each bad byte
// instead of making dump() throw. Every document shadecheck writes goes through it.
std::string dump_json(const nlohmann::json& document, int indent = 2);

}  // namespace shadecheck
