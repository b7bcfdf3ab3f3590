#include "report/render.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

namespace shadecheck {

namespace {

// The text format is one diagnostic a line: a line break (or any other control character but
// tab, which could move a terminal's cursor) inside a part is written as \xNN.
std::string one_line(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t') || u == 0x7F)
      out += fmt::format("\\x{:02X}", u);
    else
      out += c;
  }
  return out;
}

}  // namespace

namespace {

// The escapes clang uses on a terminal: the place and message bold, the severity in its colour.
constexpr std::string_view kBold = "\x1b[1m", kReset = "\x1b[0m", kGreen = "\x1b[1;32m";

std::string_view severity_colour(Severity severity) {
  switch (severity) {
    case Severity::Error:
      return "\x1b[1;31m";
    case Severity::Warning:
      return "\x1b[1;35m";
    case Severity::Note:
      break;
  }
  return "\x1b[1;36m";
}

}  // namespace

std::string format_diagnostic(const Diagnostic& raw, bool colour) {
  const Diagnostic d = renderable(raw);
  std::string where = d.file.empty() ? "shadecheck" : one_line(d.file);
  if (d.line > 0) where += fmt::format(":{}", d.line);
  if (d.line > 0 && d.column > 0) where += fmt::format(":{}", d.column);
  std::string text =
      colour
          ? fmt::format("{}{}:{} {}{}:{} {}{}{}", kBold, where, kReset, severity_colour(d.severity),
                        to_string(d.severity), kReset, kBold, one_line(d.message), kReset)
          : fmt::format("{}: {}: {}", where, to_string(d.severity), one_line(d.message));
  if (!d.rule.empty()) text += fmt::format(" [{}]", one_line(d.rule));
  return text;
}

void render_text(const Diagnostics& diags, std::ostream& out, bool colour) {
  render_each(diags.items(), [&](const Diagnostic& d, std::size_t) {
    out << format_diagnostic(d, colour) + '\n';
  });
}

SourceTexts SourceTexts::from_disk(std::size_t max_bytes) {
  return SourceTexts([max_bytes](const std::string& file) -> std::optional<std::string> {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
    const auto size = std::filesystem::file_size(file, ec);
    if (ec || size > max_bytes) return std::nullopt;
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  });
}

void SourceTexts::add(const std::string& name, std::string text) { known_[name] = std::move(text); }

const std::string* SourceTexts::find(const std::string& file) {
  auto it = known_.find(file);
  if (it == known_.end()) {
    // Diagnostics come a file at a time: only the last file's text is worth keeping.
    for (auto k = known_.begin(); k != known_.end();)
      k = k->second ? std::next(k) : known_.erase(k);
    if (known_.size() > 8) known_.clear();
    it = known_.emplace(file, reader_ ? reader_(file) : std::nullopt).first;
  }
  return it->second ? &*it->second : nullptr;
}

namespace {

bool word_byte(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// The width a terminal gives `s`: a code point a column, a tab kept as a tab.
std::string blanks_under(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '\t') {
      out += '\t';
    } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
      out += ' ';
    }
  }
  return out;
}

}  // namespace

std::string source_excerpt(const Diagnostic& d, std::string_view text, bool colour) {
  if (d.line <= 0) return {};
  std::size_t start = 0;
  for (int line = 1; line < d.line; ++line) {
    start = text.find('\n', start);
    if (start == std::string_view::npos) return {};
    ++start;
  }
  if (start > text.size()) return {};
  std::size_t end = text.find('\n', start);
  if (end == std::string_view::npos) end = text.size();
  std::string_view line = text.substr(start, end - start);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const std::size_t column = d.column > 0 ? static_cast<std::size_t>(d.column - 1) : 0;
  if (column > line.size()) return {};
  // A minified script's line can be a megabyte long: a line over kLong bytes is shown as the
  // kContext bytes either side of the column.
  constexpr std::size_t kLong = 160, kContext = 60;
  std::size_t from = line.size() > kLong && column > kContext ? column - kContext : 0;
  while (from > 0 && (static_cast<unsigned char>(line[from]) & 0xC0) == 0x80) --from;
  std::size_t to = line.size() > kLong ? std::min(line.size(), column + kContext) : line.size();
  while (to < line.size() && (static_cast<unsigned char>(line[to]) & 0xC0) == 0x80) ++to;
  const std::string before = from > 0 ? "..." : "";
  const std::string after = to < line.size() ? "..." : "";
  const std::string shown = before + std::string(line.substr(from, to - from)) + after;
  const std::string number = std::to_string(d.line);
  const std::string gutter(number.size(), ' ');
  // Made valid UTF-8, and one line, as every part of the text format is.
  const std::string safe = one_line(renderable({Severity::Note, "", 0, 0, "", shown}).message);
  std::string out = fmt::format(" {} | {}\n", number, safe);
  if (d.column > 0) {
    // Under the diagnostic's range where it has one on this line (to the line's end where the
    // range goes on past it), else under the rest of the word at the column.
    std::size_t word = column;
    if (d.end_line == d.line && d.end_column > d.column)
      word = std::min(line.size(), static_cast<std::size_t>(d.end_column - 1));
    else if (d.end_line > d.line)
      word = line.size();
    else
      while (word < line.size() && word_byte(line[word])) ++word;
    const std::size_t tildes = word > column + 1 ? word - column - 1 : 0;
    out += fmt::format(" {} | {}{}{}^{}{}\n", gutter, std::string(before.size(), ' '),
                       blanks_under(line.substr(from, column - from)), colour ? kGreen : "",
                       std::string(std::min(tildes, to - column), '~'), colour ? kReset : "");
  }
  return out;
}

void render_text(const Diagnostics& diags, std::ostream& out, SourceTexts& sources, bool colour) {
  render_each(diags.items(), [&](const Diagnostic& d, std::size_t) {
    std::string text = format_diagnostic(d, colour) + '\n';
    if (d.line > 0 && !d.file.empty()) {
      if (const std::string* source = sources.find(d.file))
        text += source_excerpt(d, *source, colour);
    }
    out << text;
  });
}

namespace {
std::string plural(int n, std::string_view word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}
}  // namespace

std::string summary_line(int files, const Diagnostics& diags) {
  return summary_line(files, diags.count(Severity::Error), diags.count(Severity::Warning));
}

std::string summary_line(int files, int errors, int warnings) {
  return fmt::format("{} checked: {}, {}", plural(files, "file"), plural(errors, "error"),
                     plural(warnings, "warning"));
}

nlohmann::json to_json(const Diagnostic& raw) {
  const Diagnostic d = renderable(raw);
  nlohmann::json j = {{"file", d.file},     {"line", d.line},
                      {"column", d.column}, {"severity", to_string(d.severity)},
                      {"rule", d.rule},     {"message", d.message}};
  // A range is given where one is known: to just before end_line:end_column, as SARIF's.
  if (d.end_line > 0 && d.end_column > 0) {
    j["end_line"] = d.end_line;
    j["end_column"] = d.end_column;
  }
  return j;
}

nlohmann::json to_json(const Diagnostics& diags, int files) {
  nlohmann::json list = nlohmann::json::array();
  render_each(diags.items(), [&](const Diagnostic& d, std::size_t) { list.push_back(to_json(d)); });
  return {{"diagnostics", list},
          {"summary",
           {{"files", files},
            {"errors", diags.count(Severity::Error)},
            {"warnings", diags.count(Severity::Warning)}}}};
}

std::string dump_json(const nlohmann::json& document, int indent) {
  return document.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace shadecheck
