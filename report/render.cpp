#include "report/render.h"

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

std::string format_diagnostic(const Diagnostic& raw) {
  const Diagnostic d = renderable(raw);
  std::string where = d.file.empty() ? "shadecheck" : one_line(d.file);
  if (d.line > 0) where += fmt::format(":{}", d.line);
  if (d.line > 0 && d.column > 0) where += fmt::format(":{}", d.column);
  std::string text = fmt::format("{}: {}: {}", where, to_string(d.severity), one_line(d.message));
  if (!d.rule.empty()) text += fmt::format(" [{}]", one_line(d.rule));
  return text;
}

void render_text(const Diagnostics& diags, std::ostream& out) {
  render_each(diags.items(),
              [&](const Diagnostic& d, std::size_t) { out << format_diagnostic(d) + '\n'; });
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
  return {{"file", d.file},     {"line", d.line},
          {"column", d.column}, {"severity", to_string(d.severity)},
          {"rule", d.rule},     {"message", d.message}};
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
