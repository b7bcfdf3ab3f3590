#include "report/diagnostic.h"

#include <algorithm>
#include <tuple>

#include "report/utf8.h"

namespace shadecheck {

std::string_view to_string(Severity severity) {
  switch (severity) {
    case Severity::Note:
      return "note";
    case Severity::Warning:
      return "warning";
    case Severity::Error:
      return "error";
  }
  return "error";
}

Diagnostic renderable(const Diagnostic& d) {
  Diagnostic safe = d;
  safe.file = escape_invalid_utf8(d.file);
  safe.rule = escape_invalid_utf8(d.rule);
  safe.message = escape_invalid_utf8(d.message);
  return safe;
}

// Only the location and a fixed sentence: the text that could not be rendered is left out.
Diagnostic unrenderable(const Diagnostic& d, const std::exception& e) {
  return {Severity::Error,
          escape_invalid_utf8(d.file),
          d.line,
          d.column,
          "output",
          "a diagnostic could not be rendered in this format: " + escape_invalid_utf8(e.what())};
}

void Diagnostics::add(Diagnostic d) { items_.push_back(renderable(d)); }

void Diagnostics::error(std::string file, int line, int column, std::string rule,
                        std::string message) {
  add({Severity::Error, std::move(file), line, column, std::move(rule), std::move(message)});
}

void Diagnostics::warning(std::string file, int line, int column, std::string rule,
                          std::string message) {
  add({Severity::Warning, std::move(file), line, column, std::move(rule), std::move(message)});
}

// Through add(), since other's items may have been changed through items().
void Diagnostics::append(const Diagnostics& other) {
  items_.reserve(items_.size() + other.items_.size());
  for (const auto& d : other.items_) add(d);
}

int Diagnostics::count(Severity severity) const {
  return static_cast<int>(std::count_if(
      items_.begin(), items_.end(), [&](const Diagnostic& d) { return d.severity == severity; }));
}

void Diagnostics::sort() {
  std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.file, a.line, a.column) < std::tie(b.file, b.line, b.column);
  });
}

}  // namespace shadecheck
