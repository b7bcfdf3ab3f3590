#include "report/codequality.h"

#include "report/sarif.h"

namespace shadecheck {

std::string_view codequality_severity(Severity severity) {
  switch (severity) {
    case Severity::Note:
      return "info";
    case Severity::Warning:
      return "minor";
    case Severity::Error:
      return "major";
  }
  return "major";
}

nlohmann::json to_codequality(const Diagnostics& diags) {
  const auto fingerprints = diagnostic_fingerprints(diags);
  nlohmann::json issues = nlohmann::json::array();
  render_each(diags.items(), [&](const Diagnostic& d, std::size_t i) {
    issues.push_back({{"type", "issue"},
                      {"description", d.message},
                      {"check_name", d.rule.empty() ? "shadecheck" : d.rule},
                      {"categories", nlohmann::json::array({"Bug Risk"})},
                      {"fingerprint", fingerprints[i]},
                      {"severity", codequality_severity(d.severity)},
                      {"location",
                       {{"path", d.file.empty() ? "." : repository_path(d.file)},
                        {"lines", {{"begin", d.line > 0 ? d.line : 1}}}}}});
  });
  return issues;
}

}  // namespace shadecheck
