// `junit_xml()` parsed as Jenkins, GitLab and the GitHub test-report actions read JUnit XML:
// <testsuites>/<testsuite tests failures errors time>/<testcase classname name time>, a
// <failure type message> or <error> in a test case that did not pass.
#include <cstdlib>
#include <map>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "check/fidelity.h"
#include "check/report_junit.h"
#include "report/utf8.h"

namespace shadecheck::test {
namespace {

using check::CheckResult;
using check::ProgramRun;
using check::Verdict;

pugi::xml_document parse(const std::string& xml) {
  pugi::xml_document doc;
  const auto ok = doc.load_string(xml.c_str());
  EXPECT_TRUE(ok) << ok.description() << " at offset " << ok.offset << "\n" << xml;
  return doc;
}

ProgramRun make_run(const std::string& program, runner::BackendKind backend, Verdict verdict,
                    std::string reason) {
  ProgramRun run;
  run.program = program;
  run.scene_file = "shaders/" + program + ".scene.toml";
  run.backend = backend;
  run.judgement = {verdict, std::move(reason)};
  run.backend_first_frame_ms = 20.0;
  run.backend_frame_ms = 5.0;
  run.reference_ms = 24.0;
  run.compare_ms = 1.0;
  return run;
}

TEST(JUnit, OneTestCasePerProgramAndBackend) {
  CheckResult result;
  result.runs.push_back(make_run("LightedCube", runner::BackendKind::Llvmpipe, Verdict::Pass, ""));
  result.runs.push_back(make_run("LightedCube", runner::BackendKind::Softpipe,
                                 Verdict::FailTolerance,
                                 "17098 of 49332 pixels differ <beyond> the \"bound\" & more"));
  result.runs.back().diagnostics.warning("shaders/LightedCube.frag", 3, 1, "backend-compile",
                                         "a driver warning");
  result.wall_seconds = 1.25;
  const auto doc = parse(check::junit_xml(result));

  const auto suites = doc.child("testsuites");
  ASSERT_TRUE(suites);
  EXPECT_STREQ(suites.attribute("tests").value(), "2");
  EXPECT_STREQ(suites.attribute("failures").value(), "1");
  EXPECT_STREQ(suites.attribute("errors").value(), "0");
  EXPECT_DOUBLE_EQ(suites.attribute("time").as_double(), 1.25);
  const auto suite = suites.child("testsuite");
  EXPECT_STREQ(suite.attribute("tests").value(), "2");
  EXPECT_STREQ(suite.attribute("failures").value(), "1");

  std::vector<pugi::xml_node> cases;
  for (auto c : suite.children("testcase")) cases.push_back(c);
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_STREQ(cases[0].attribute("classname").value(), "LightedCube");
  EXPECT_STREQ(cases[0].attribute("name").value(), "llvmpipe");
  EXPECT_DOUBLE_EQ(cases[0].attribute("time").as_double(), 0.05);
  EXPECT_FALSE(cases[0].child("failure"));
  EXPECT_STREQ(cases[1].attribute("name").value(), "softpipe");
  const auto failure = cases[1].child("failure");
  ASSERT_TRUE(failure);
  EXPECT_STREQ(failure.attribute("type").value(), "fail-tolerance");
  EXPECT_STREQ(failure.attribute("message").value(),
               "17098 of 49332 pixels differ <beyond> the \"bound\" & more");
  EXPECT_NE(std::string(failure.child_value()).find("pixels compared"), std::string::npos);
  EXPECT_NE(std::string(cases[1].child("system-out").child_value()).find("[backend-compile]"),
            std::string::npos);
}

// A pass with a suspicious fidelity finding stays a passing case, with the finding in its
// properties and output; --strict makes it a failure of type fail-fidelity.
TEST(JUnit, ASuspiciousPassCarriesItsFinding) {
  CheckResult result;
  ProgramRun run =
      make_run("PointLightedSphere_perFragment", runner::BackendKind::Softpipe, Verdict::Pass, "");
  run.declared_fragment_precision = "mediump";
  check::Fidelity f;
  f.own_pass = true;
  f.pixels_compared = 49520;
  f.pixels_beyond_bound = 37544;
  f.bound_factor = 29.1;
  f.worst = {221, 200, 0, 0.67494, 0.68165, 2.3e-4};
  f.suspicious = true;
  f.diagnosis = "normalize forgotten on the interpolated normal";
  run.fidelity = f;
  result.runs.push_back(run);
  {
    const auto c =
        parse(check::junit_xml(result)).child("testsuites").child("testsuite").child("testcase");
    EXPECT_FALSE(c.child("failure"));
    std::map<std::string, std::string> properties;
    for (auto p : c.child("properties").children("property"))
      properties[p.attribute("name").value()] = p.attribute("value").value();
    EXPECT_EQ(properties["suspicious"], "true");
    EXPECT_EQ(properties["fidelity_bound_factor"], "29.1");
    EXPECT_EQ(properties["fidelity_pixels_beyond_bound"], "37544");
    EXPECT_NE(
        std::string(c.child("system-out").child_value()).find("suspicious: The image conforms"),
        std::string::npos);
  }
  check::apply_strict(result);
  const auto suites = parse(check::junit_xml(result)).child("testsuites");
  EXPECT_STREQ(suites.attribute("failures").value(), "1");
  const auto failure = suites.child("testsuite").child("testcase").child("failure");
  ASSERT_TRUE(failure);
  EXPECT_STREQ(failure.attribute("type").value(), "fail-fidelity");
  EXPECT_NE(std::string(failure.attribute("message").value()).find("normalize forgotten"),
            std::string::npos);
}

TEST(JUnit, InputErrorsAreErrorTestCases) {
  CheckResult result;
  result.diagnostics.error("shaders/Broken.scene.toml", 4, 1, "scene-missing-field",
                           "no [light] table");
  result.diagnostics.warning("shaders/Other.scene.toml", 2, 1, "scene-unknown-key", "unknown key");
  result.input_error = true;
  const auto doc = parse(check::junit_xml(result));
  const auto suite = doc.child("testsuites").child("testsuite");
  EXPECT_STREQ(suite.attribute("tests").value(), "1");
  EXPECT_STREQ(suite.attribute("errors").value(), "1");
  const auto c = suite.child("testcase");
  EXPECT_STREQ(c.attribute("classname").value(), "Broken");
  EXPECT_STREQ(c.attribute("name").value(), "input");
  EXPECT_STREQ(c.child("error").attribute("type").value(), "scene-missing-field");
  EXPECT_NE(std::string(suite.child("system-err").child_value()).find("scene-unknown-key"),
            std::string::npos);
}

TEST(JUnit, ControlCharactersDoNotBreakTheXml) {
  CheckResult result;
  result.runs.push_back(make_run("P", runner::BackendKind::Llvmpipe, Verdict::Crashed,
                                 std::string("log: \x01\x1b[0m")));
  const auto doc = parse(check::junit_xml(result));
  EXPECT_STREQ(doc.child("testsuites")
                   .child("testsuite")
                   .child("testcase")
                   .child("failure")
                   .attribute("type")
                   .value(),
               "crashed");
}

// pugixml does not check the encoding or XML 1.0's Char production: the test does.
bool is_xml_text(const std::string& xml) {
  if (!is_valid_utf8(xml)) return false;
  for (std::size_t i = 0; i < xml.size(); ++i) {
    const auto c = static_cast<unsigned char>(xml[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return false;
    if (xml.compare(i, 3, "\xEF\xBF\xBE") == 0 || xml.compare(i, 3, "\xEF\xBF\xBF") == 0)
      return false;
  }
  return true;
}

// Program names, paths, reasons and diagnostics with invalid UTF-8, XML's special characters,
// control characters, U+FFFE and very long text: the document stays well-formed, every case in it.
TEST(JUnit, HostileTextKeepsTheXmlWellFormed) {
  CheckResult result;
  const std::string special = "<a href=\"x\">&amp; 'q'</a>]]>";
  result.runs.push_back(
      make_run("P\xF0\x89\x90\x96" + special, runner::BackendKind::Llvmpipe, Verdict::FailTolerance,
               "reason \xFF\x01\x1B[0m \xEF\xBF\xBE " + special + std::string(100000, 'r')));
  result.runs.back().scene_file = "dir\xC0\xAF/P.scene.toml";
  result.runs.back().diagnostics.warning("s\xED\xA0\x80.frag", 2, 3, "backend-compile",
                                         "warn " + special + "\n\x02");
  result.runs.push_back(make_run("Q", runner::BackendKind::Softpipe, Verdict::Pass, ""));
  result.diagnostics.error("in\xFF.scene.toml", 1, 1, "scene-parse\xFE",
                           special + " \xF4\x90\x80\x80");
  result.diagnostics.items().push_back(
      {Severity::Error, "raw\xC1.scene.toml", 0, 0, "input", "raw \xF5 bytes"});
  const std::string xml = check::junit_xml(result);
  EXPECT_TRUE(is_xml_text(xml));
  const auto doc = parse(xml);
  const auto suite = doc.child("testsuites").child("testsuite");
  std::vector<pugi::xml_node> cases;
  for (auto c : suite.children("testcase")) cases.push_back(c);
  ASSERT_EQ(cases.size(), 4u);  // two runs and the two files with input errors
  EXPECT_EQ(std::string(cases[0].attribute("classname").value()),
            "P\\xF0\\x89\\x90\\x96" + special);
  EXPECT_STREQ(cases[0].attribute("file").value(), "dir\\xC0\\xAF/P.scene.toml");
  const std::string reason = cases[0].child("failure").attribute("message").value();
  EXPECT_EQ(reason.substr(0, 26),
            "reason \\xFF?"
            "?[0m ? <a href");  // two strings: no trigraph
  EXPECT_NE(std::string(cases[0].child("system-out").child_value())
                .find("s\\xED\\xA0\\x80.frag:2:3: warning: warn <a"),
            std::string::npos);
  EXPECT_STREQ(cases[1].attribute("name").value(), "softpipe");
  EXPECT_STREQ(cases[2].attribute("file").value(), "in\\xFF.scene.toml");
  EXPECT_STREQ(cases[2].child("error").attribute("type").value(), "scene-parse\\xFE");
  EXPECT_EQ(std::string(cases[2].child("error").attribute("message").value()),
            special + " \\xF4\\x90\\x80\\x80");
  EXPECT_STREQ(cases[3].attribute("file").value(), "raw\\xC1.scene.toml");
  EXPECT_STREQ(cases[3].child("error").attribute("message").value(), "raw \\xF5 bytes");
}

// A real check: the clamp_dropped case fails on llvmpipe, and says why.
TEST(JUnit, FromARealCheck) {
  check::CheckOptions options;
  options.backends = {runner::BackendKind::Llvmpipe};
  const auto result =
      check::run_check(SHADECHECK_SOURCE_DIR "/tests/check_cases/clamp_dropped", options);
  const auto doc = parse(check::junit_xml(result));
  const auto c = doc.child("testsuites").child("testsuite").child("testcase");
  EXPECT_STREQ(c.attribute("classname").value(), "clamp_dropped");
  EXPECT_STREQ(c.attribute("name").value(), "llvmpipe");
  EXPECT_GT(c.attribute("time").as_double(), 0.0);
  EXPECT_STREQ(c.child("failure").attribute("type").value(), "fail-tolerance");
  EXPECT_NE(std::string(c.child("failure").attribute("message").value()).find("clamp at 0 dropped"),
            std::string::npos);
}

}  // namespace
}  // namespace shadecheck::test
