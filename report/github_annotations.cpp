#include "report/github_annotations.h"

#include <cstdlib>
#include <string_view>

#include "report/sarif.h"

namespace shadecheck {

namespace {

// The escaping of @actions/core's command.ts, which the runner reverses.
std::string escape_data(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '%')
      out += "%25";
    else if (c == '\r')
      out += "%0D";
    else if (c == '\n')
      out += "%0A";
    else
      out += c;
  }
  return out;
}

std::string escape_property(std::string_view s) {
  std::string out;
  for (char c : escape_data(s)) {
    if (c == ':')
      out += "%3A";
    else if (c == ',')
      out += "%2C";
    else
      out += c;
  }
  return out;
}

std::string_view command(Severity s) {
  switch (s) {
    case Severity::Note:
      return "notice";
    case Severity::Warning:
      return "warning";
    case Severity::Error:
      return "error";
  }
  return "error";
}

}  // namespace

bool running_in_github_actions() {
  const char* v = std::getenv("GITHUB_ACTIONS");
  return v != nullptr && std::string_view(v) == "true";
}

std::string github_annotation(const Diagnostic& raw) {
  const Diagnostic d = renderable(raw);
  std::string properties;
  auto add = [&](std::string_view key, const std::string& value) {
    properties +=
        (properties.empty() ? " " : ",") + std::string(key) + "=" + escape_property(value);
  };
  // The runner resolves `file` against the workspace, as code scanning does: same path rule.
  if (!d.file.empty()) add("file", repository_path(d.file));
  if (!d.file.empty() && d.line > 0) add("line", std::to_string(d.line));
  if (!d.file.empty() && d.line > 0 && d.column > 0) add("col", std::to_string(d.column));
  if (!d.rule.empty()) add("title", d.rule);
  return "::" + std::string(command(d.severity)) + properties + "::" + escape_data(d.message);
}

std::string github_annotations(const Diagnostics& diags) {
  std::string out;
  render_each(diags.items(),
              [&](const Diagnostic& d, std::size_t) { out += github_annotation(d) + "\n"; });
  return out;
}

}  // namespace shadecheck
