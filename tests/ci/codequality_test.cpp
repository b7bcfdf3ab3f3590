// `--format codequality` as GitLab reads it (docs.gitlab.com, "Code Quality", "Implement a
// custom tool"): an array of issues, each with description, check_name, fingerprint, severity
// (info, minor, major, critical, blocker), location.path relative to the repository and
// location.lines.begin.
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "report/codequality.h"
#include "run_cli.h"

namespace shadecheck::test {
namespace {

using nlohmann::json;

std::vector<std::string> codequality_problems(const json& report) {
  std::vector<std::string> p;
  if (!report.is_array()) return {"the report is not an array"};
  static const std::set<std::string> severities = {"info", "minor", "major", "critical", "blocker"};
  std::set<std::string> fingerprints;
  for (std::size_t i = 0; i < report.size(); ++i) {
    const json& issue = report[i];
    const std::string w = "[" + std::to_string(i) + "]";
    for (const char* key : {"description", "check_name", "fingerprint", "severity"}) {
      if (!issue.contains(key) || !issue[key].is_string() || issue[key].get<std::string>().empty())
        p.push_back(w + "." + key + " is required");
    }
    if (issue.contains("severity") && !severities.contains(issue["severity"].get<std::string>()))
      p.push_back(w + ".severity is not a GitLab severity");
    if (issue.contains("fingerprint") &&
        !fingerprints.insert(issue["fingerprint"].get<std::string>()).second)
      p.push_back(w + ".fingerprint repeats; GitLab keeps only one issue per fingerprint");
    const json location = issue.value("location", json::object());
    const std::string path = location.value("path", "");
    if (path.empty() || path.starts_with("/") || path.starts_with("./"))
      p.push_back(w + ".location.path is not relative");
    const json lines = location.value("lines", json::object());
    if (!lines.contains("begin") || !lines["begin"].is_number_integer() ||
        lines["begin"].get<int>() < 1)
      p.push_back(w + ".location.lines.begin must be an integer >= 1");
  }
  return p;
}

TEST(CodeQuality, MeetsGitLabsFormat) {
  const auto run = run_cli({"lint", "--format", "codequality", "tests/lint_cases/unused.bad.vert",
                            "tests/lint_cases/packing-uniforms.bad.frag",
                            "tests/lint_cases/character-set.bad.frag"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "");
  const json report = json::parse(run.out);
  EXPECT_EQ(codequality_problems(report), std::vector<std::string>{});
  ASSERT_EQ(report.size(), 6u);
  EXPECT_EQ(report[0]["check_name"], "unused-attribute");
  EXPECT_EQ(report[0]["description"], "attribute 'a_Color' is declared but never used");
  EXPECT_EQ(report[0]["severity"], "minor");
  EXPECT_EQ(report[0]["location"]["path"], "tests/lint_cases/unused.bad.vert");
  EXPECT_EQ(report[0]["location"]["lines"]["begin"], 1);
  // The packing rule is about the whole shader: GitLab still needs a line.
  EXPECT_EQ(report[3]["check_name"], "webgl-packing-uniforms");
  EXPECT_EQ(report[3]["severity"], "major");
  EXPECT_EQ(report[3]["location"]["lines"]["begin"], 1);
}

TEST(CodeQuality, FingerprintsAreSarifsAndStable) {
  const auto a = run_cli({"lint", "--format", "codequality", "tests/lint_cases/unused.bad.vert"});
  const auto b = run_cli({"lint", "--format", "codequality", "tests/lint_cases/unused.bad.vert"});
  EXPECT_EQ(a.out, b.out);
  const auto sarif =
      json::parse(run_cli({"lint", "--format", "sarif", "tests/lint_cases/unused.bad.vert"}).out);
  const json report = json::parse(a.out);
  for (std::size_t i = 0; i < report.size(); ++i) {
    EXPECT_EQ(report[i]["fingerprint"],
              sarif["runs"][0]["results"][i]["partialFingerprints"]["shadecheck/v1"]);
  }
}

TEST(CodeQuality, CleanShadersGiveAnEmptyArray) {
  const auto run = run_cli({"validate", "--format", "codequality", "shaders"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(json::parse(run.out), json::array());
}

TEST(CodeQuality, DiagnosticAboutNoFileStillHasAPath) {
  Diagnostics d;
  d.error("", 0, 0, "input", "4097 files given; the limit is 4096");
  d.add({Severity::Note, "./shaders/x.frag", 4, 2, "", "a note"});
  const json report = to_codequality(d);
  EXPECT_EQ(codequality_problems(report), std::vector<std::string>{});
  EXPECT_EQ(report[0]["location"]["path"], ".");
  EXPECT_EQ(report[1]["location"]["path"], "shaders/x.frag");
  EXPECT_EQ(report[1]["severity"], "info");
  EXPECT_EQ(report[1]["check_name"], "shadecheck");
}

}  // namespace
}  // namespace shadecheck::test
