// Where diagnostics point, and the stretch they are about, in every format: the unclamped dot
// product at `dot` over the whole call, a missing ';' at the end of its statement, and the
// diagnostics of port for a shader found in a JavaScript file in that file's lines.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

const std::string kVert = "tests/sources/samples/LightedCube.vert";

nlohmann::json only(const nlohmann::json& diagnostics, const std::string& rule) {
  for (const auto& d : diagnostics) {
    if (d["rule"] == rule) return d;
  }
  ADD_FAILURE() << "no " << rule << " in " << diagnostics.dump();
  return {};
}

TEST(Positions, UnclampedDotPointsAtDotAndSpansTheCall) {
  // line 12: "  float nDotL = dot(u_LightDirection, normal);": `dot` at 17, ')' at 45.
  const auto json = run_cli({"lint", "--format", "json", kVert});
  const auto d = only(nlohmann::json::parse(json.out)["diagnostics"], "unclamped-dot");
  EXPECT_EQ(d["line"], 12);
  EXPECT_EQ(d["column"], 17);
  EXPECT_EQ(d["end_line"], 12);
  EXPECT_EQ(d["end_column"], 46);

  const auto sarif = nlohmann::json::parse(run_cli({"lint", "--format", "sarif", kVert}).out);
  bool found = false;
  for (const auto& r : sarif["runs"][0]["results"]) {
    if (r["ruleId"] != "unclamped-dot") continue;
    const auto& region = r["locations"][0]["physicalLocation"]["region"];
    EXPECT_EQ(region["startColumn"], 17);
    EXPECT_EQ(region["endLine"], 12);
    EXPECT_EQ(region["endColumn"], 46);
    found = true;
  }
  EXPECT_TRUE(found);

  const auto text = run_cli({"lint", kVert});
  // The caret under `dot`, and a tilde under each other byte of the call.
  EXPECT_NE(text.err.find(" 12 |   float nDotL = dot(u_LightDirection, normal);\n"
                          "    |                 ^" +
                          std::string(28, '~') + "\n"),
            std::string::npos)
      << text.err;
}

TEST(Positions, TheSameInTheScriptItWasFoundIn) {
  // The same line in the script: three lines down, three columns right.
  const auto json = run_cli({"lint", "--format", "json", "tests/sources/samples/LightedCube.js"});
  const auto d = only(nlohmann::json::parse(json.out)["diagnostics"], "unclamped-dot");
  EXPECT_EQ(d["line"], 15);
  EXPECT_EQ(d["column"], 20);
  EXPECT_EQ(d["end_line"], 15);
  EXPECT_EQ(d["end_column"], 49);
}

TEST(Positions, AMissingSemicolonIsReportedWhereItGoes) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/s.frag",
             "precision mediump float;\n"
             "void main() {\n"
             "  vec4 colour = vec4(1.0)\n"
             "  gl_FragColor = colour;\n"
             "}\n");
  const auto run = run_cli({"lint", "s.frag"}, dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("s.frag:3:26: error: expected ';' at the end of this statement, before "
                         "'gl_FragColor' [glsl-compile]\n"
                         " 3 |   vec4 colour = vec4(1.0)\n"
                         "   |                          ^\n"),
            std::string::npos)
      << run.err;
}

TEST(Positions, AQuotedTokenIsTheRange) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/s.frag",
             "precision mediump float;\nvoid main() { gl_FragColor = vec4(u_Missing); }\n");
  const auto d = nlohmann::json::parse(
      run_cli({"lint", "--format", "json", "s.frag"}, dir).out)["diagnostics"][0];
  EXPECT_EQ(d["line"], 2);
  EXPECT_EQ(d["column"], 35);
  EXPECT_EQ(d["end_column"], 44);
}

TEST(Positions, PortNamesTheScriptsLines) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/app.js",
             "// the page's shaders\n"
             "const FSHADER_SOURCE =\n"
             "  'precision mediump float;\\n' +\n"
             "  'void main() { gl_FragColor = vec4(u_Missing); }';\n");
  const auto run = run_cli({"port", "--target", "glsl330", "app.js"}, dir);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("app.js:4:38: error: 'u_Missing'"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("app.js:2:"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace shadecheck::test
