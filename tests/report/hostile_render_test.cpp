// Every diagnostic renderer (text, JSON, SARIF, GitLab Code Quality, GitHub workflow commands) fed
// diagnostics built from hostile bytes: invalid UTF-8, control characters, very long text, and the
// characters that break workflow commands. Each output must stay well-formed and keep every
// diagnostic. (JUnit XML is checked in tests/ci/junit_test.cpp, which has pugixml.)
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "report/codequality.h"
#include "report/github_annotations.h"
#include "report/render.h"
#include "report/sarif.h"
#include "report/utf8.h"

namespace shadecheck::test {
namespace {

const std::string kBadChar =
    "character '\xF0\x89\x90\x96' is outside the GLSL ES source character set";
const std::string kBadCharShown =
    "character '\\xF0\\x89\\x90\\x96' is outside the GLSL ES source character set";
const std::string kControls = std::string(
                                  "a\x01"
                                  "b\x1B[31mred\rback\nnext\x7F") +
                              '\0' + "end";
const std::string kWorkflow = "100% done\n::error file=x.frag::injected\r\n%0A, a:b";

std::string long_text() {
  std::string s;
  for (int i = 0; i < 20000; ++i) s += "long text \xFF\xC3\xA9 ";
  return s;
}

// Added through add() and, bypassing it, straight into items(): the renderers must cope with both.
Diagnostics hostile() {
  Diagnostics diags;
  diags.error(
      "sh\xF0\x89"
      "ader.frag",
      3, 7, "webgl-character-set", kBadChar);
  diags.warning("ctl\t.frag", 1, 1, "unused-uniform", kControls);
  diags.error("long.frag", 2, 0, "glsl-compile", long_text());
  diags.error("a,b:c%d.frag", 4, 2, "x::y,z", kWorkflow);
  diags.items().push_back(
      {Severity::Note, "raw\xC0\xAF.vert", 5, 1, "bad\xFFrule", "raw \xED\xA0\x80 surrogate"});
  diags.items().push_back({Severity::Error, "", 0, 0, "", "no file, no rule"});
  return diags;
}

TEST(HostileRender, AddStoresValidUtf8) {
  const Diagnostics diags = hostile();
  EXPECT_EQ(diags.items()[0].file, "sh\\xF0\\x89ader.frag");
  EXPECT_EQ(diags.items()[0].message, kBadCharShown);
  EXPECT_EQ(diags.items()[1].message, kControls);  // valid UTF-8: stored as given
  EXPECT_TRUE(is_valid_utf8(diags.items()[2].message));
  const Diagnostic shown = renderable(diags.items()[4]);
  EXPECT_EQ(shown.file, "raw\\xC0\\xAF.vert");
  EXPECT_EQ(shown.rule, "bad\\xFFrule");
  EXPECT_EQ(shown.message, "raw \\xED\\xA0\\x80 surrogate");
}

TEST(HostileRender, TextIsOneValidLinePerDiagnostic) {
  const Diagnostics diags = hostile();
  std::ostringstream out;
  render_text(diags, out);
  const std::string text = out.str();
  EXPECT_TRUE(is_valid_utf8(text));
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), diags.items().size()) << text.substr(0, 2000);
  EXPECT_EQ(lines[0],
            "sh\\xF0\\x89ader.frag:3:7: error: " + kBadCharShown + " [webgl-character-set]");
  EXPECT_EQ(lines[1],
            "ctl\t.frag:1:1: warning: a\\x01b\\x1B[31mred\\x0Dback\\x0Anext\\x7F\\x00end "
            "[unused-uniform]");
  EXPECT_EQ(lines[4], "raw\\xC0\\xAF.vert:5:1: note: raw \\xED\\xA0\\x80 surrogate [bad\\xFFrule]");
  EXPECT_EQ(lines[5], "shadecheck: error: no file, no rule");
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.find('\x1B'), std::string::npos);
}

TEST(HostileRender, JsonDumpsStrictlyAndParsesBack) {
  const Diagnostics diags = hostile();
  std::string dumped;
  ASSERT_NO_THROW(dumped =
                      to_json(diags, 6).dump(2));  // the strict handler throws on invalid UTF-8
  const auto j = nlohmann::json::parse(dumped);
  ASSERT_EQ(j["diagnostics"].size(), diags.items().size());
  EXPECT_EQ(j["diagnostics"][0]["file"], "sh\\xF0\\x89ader.frag");
  EXPECT_EQ(j["diagnostics"][0]["message"], kBadCharShown);
  EXPECT_EQ(j["diagnostics"][1]["message"], kControls);  // JSON escapes control characters itself
  EXPECT_EQ(j["diagnostics"][2]["message"], escape_invalid_utf8(long_text()));
  EXPECT_EQ(j["diagnostics"][3]["message"], kWorkflow);
  EXPECT_EQ(j["diagnostics"][4]["rule"], "bad\\xFFrule");
  EXPECT_EQ(j["summary"]["errors"], 4);
}

TEST(HostileRender, SarifDumpsStrictlyAndEachResultNamesItsRule) {
  const Diagnostics diags = hostile();
  std::string dumped;
  ASSERT_NO_THROW(dumped = to_sarif(diags, "0.0.0").dump(2));
  const auto j = nlohmann::json::parse(dumped);
  const auto& run = j["runs"][0];
  const auto& results = run["results"];
  ASSERT_EQ(results.size(), diags.items().size());
  for (const auto& r : results) {
    if (!r.contains("ruleId")) continue;
    EXPECT_EQ(run["tool"]["driver"]["rules"][r["ruleIndex"].get<std::size_t>()]["id"], r["ruleId"]);
  }
  EXPECT_EQ(results[0]["message"]["text"], kBadCharShown);
  // The URI is the file name as every format shows it (\xNN), percent-encoded.
  EXPECT_EQ(results[0]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
            "sh%5CxF0%5Cx89ader.frag");
  EXPECT_EQ(results[4]["ruleId"], "bad\\xFFrule");
  EXPECT_FALSE(results[5].contains("ruleId"));
}

TEST(HostileRender, CodeQualityDumpsStrictly) {
  const Diagnostics diags = hostile();
  std::string dumped;
  ASSERT_NO_THROW(dumped = to_codequality(diags).dump(2));
  const auto j = nlohmann::json::parse(dumped);
  ASSERT_EQ(j.size(), diags.items().size());
  EXPECT_EQ(j[0]["description"], kBadCharShown);
  EXPECT_EQ(j[0]["location"]["path"], "sh\\xF0\\x89ader.frag");
  EXPECT_EQ(j[4]["check_name"], "bad\\xFFrule");
  EXPECT_EQ(j[5]["location"]["path"], ".");
}

// The runner's reading of a workflow command (actions/runner ActionCommand.TryParseV2): the
// command and its properties end at the first "::", properties split at ',' and '=', then
// %0D %0A %3A %2C %25 are unescaped.
struct Command {
  std::string name, message;
  std::vector<std::pair<std::string, std::string>> properties;
};

std::string unescape(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"%0D", "\r"}, {"%0A", "\n"}, {"%3A", ":"}, {"%2C", ","}, {"%25", "%"}}) {
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, 3, to);
  }
  return s;
}

Command parse_command(const std::string& line) {
  Command c;
  EXPECT_TRUE(line.starts_with("::")) << line;
  const auto end = line.find("::", 2);
  EXPECT_NE(end, std::string::npos) << line;
  const std::string info = line.substr(2, end - 2);
  c.message = unescape(line.substr(end + 2));
  const auto space = info.find(' ');
  c.name = info.substr(0, space);
  if (space == std::string::npos) return c;
  std::istringstream props(info.substr(space + 1));
  for (std::string p; std::getline(props, p, ',');) {
    const auto eq = p.find('=');
    EXPECT_NE(eq, std::string::npos) << p;
    c.properties.emplace_back(p.substr(0, eq), unescape(p.substr(eq + 1)));
  }
  return c;
}

TEST(HostileRender, GithubAnnotationsParseBackToTheDiagnostics) {
  const Diagnostics diags = hostile();
  const std::string out = github_annotations(diags);
  EXPECT_TRUE(is_valid_utf8(out));
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), diags.items().size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].find('\r'), std::string::npos) << i;
    const Command c = parse_command(lines[i]);
    const Diagnostic d = renderable(diags.items()[i]);
    EXPECT_EQ(c.message, d.message) << i;
    EXPECT_EQ(c.name, i == 1 ? "warning" : i == 4 ? "notice" : "error");
    for (const auto& [key, value] : c.properties) {
      if (key == "file")
        EXPECT_EQ(value, repository_path(d.file)) << i;
      else if (key == "title")
        EXPECT_EQ(value, d.rule) << i;
      else
        EXPECT_TRUE(key == "line" || key == "col") << key;
    }
  }
  const Command workflow = parse_command(lines[3]);
  ASSERT_EQ(workflow.properties.size(), 4u);
  EXPECT_EQ(workflow.properties[0], (std::pair<std::string, std::string>{"file", "a,b:c%d.frag"}));
  EXPECT_EQ(workflow.properties[3], (std::pair<std::string, std::string>{"title", "x::y,z"}));
  EXPECT_EQ(workflow.message, kWorkflow);
}

TEST(HostileRender, OneDiagnosticThatCannotBeRenderedCostsNoOther) {
  const Diagnostics diags = hostile();
  std::vector<std::string> rendered;
  render_each(diags.items(), [&](const Diagnostic& d, std::size_t i) {
    if (i == 2 && d.rule != "output") throw std::length_error("too long for this format");
    rendered.push_back(d.rule + " " + d.message.substr(0, 100));
  });
  ASSERT_EQ(rendered.size(), diags.items().size());
  EXPECT_EQ(rendered[2],
            "output a diagnostic could not be rendered in this format: too long for this format");
  EXPECT_EQ(rendered[3].substr(0, 6), "x::y,z");
  // A diagnostic that cannot be rendered even so is left out; the others stay.
  rendered.clear();
  render_each(diags.items(), [&](const Diagnostic&, std::size_t i) {
    if (i == 0) throw std::runtime_error("never");
    rendered.push_back(std::to_string(i));
  });
  EXPECT_EQ(rendered, (std::vector<std::string>{"1", "2", "3", "4", "5"}));
}

TEST(HostileRender, DumpJsonReplacesWhatIsNotUtf8) {
  const nlohmann::json j = {{"path", "dir\xFF/x.frag"}};
  EXPECT_THROW((void)j.dump(), nlohmann::json::type_error);
  const std::string dumped = dump_json(j, -1);
  EXPECT_EQ(nlohmann::json::parse(dumped)["path"], "dir\xEF\xBF\xBD/x.frag");
}

}  // namespace
}  // namespace shadecheck::test
