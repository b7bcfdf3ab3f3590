#include "report/render.h"

#include <fmt/format.h>

namespace shadecheck {

std::string format_diagnostic(const Diagnostic& d) {
  std::string where = d.file.empty() ? "shadecheck" : d.file;
  if (d.line > 0) where += fmt::format(":{}", d.line);
  if (d.line > 0 && d.column > 0) where += fmt::format(":{}", d.column);
  std::string text = fmt::format("{}: {}: {}", where, to_string(d.severity), d.message);
  if (!d.rule.empty()) text += fmt::format(" [{}]", d.rule);
  return text;
}

void render_text(const Diagnostics& diags, std::ostream& out) {
  for (const auto& d : diags.items()) out << format_diagnostic(d) << '\n';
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
  return fmt::format("{} checked: {}, {}", plural(files, "file"), plural(errors, "error"), plural(warnings, "warning"));
}

nlohmann::json to_json(const Diagnostic& d) {
  return {{"file", d.file},         {"line", d.line}, {"column", d.column},
          {"severity", to_string(d.severity)}, {"rule", d.rule}, {"message", d.message}};
}

nlohmann::json to_json(const Diagnostics& diags, int files) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& d : diags.items()) list.push_back(to_json(d));
  return {{"diagnostics", list},
          {"summary",
           {{"files", files}, {"errors", diags.count(Severity::Error)}, {"warnings", diags.count(Severity::Warning)}}}};
}

}  // namespace shadecheck
