// The CLI on shaders kept in JavaScript, TypeScript and HTML files.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

const std::string kSamples = "tests/sources/samples/";

nlohmann::json lint_json(const std::vector<std::string>& files) {
  std::vector<std::string> args{"lint", "--format", "json"};
  args.insert(args.end(), files.begin(), files.end());
  const auto run = run_cli(args);
  return nlohmann::json::parse(run.out);
}

// The chapter's style: both shaders in concatenated strings. Each piece of the concatenation
// stands three lines below and three columns right of the same line in the extracted file.
TEST(EmbeddedLint, SameDiagnosticsAsTheExtractedFilesAtMappedPositions) {
  const auto embedded = lint_json({kSamples + "LightedCube.js"})["diagnostics"];
  const auto extracted =
      lint_json({kSamples + "LightedCube.vert", kSamples + "LightedCube.frag"})["diagnostics"];
  ASSERT_EQ(embedded.size(), extracted.size());
  ASSERT_FALSE(embedded.empty());
  for (std::size_t i = 0; i < embedded.size(); ++i) {
    EXPECT_EQ(embedded[i]["file"], kSamples + "LightedCube.js");
    EXPECT_EQ(embedded[i]["rule"], extracted[i]["rule"]);
    EXPECT_EQ(embedded[i]["message"], extracted[i]["message"]);
    EXPECT_EQ(embedded[i]["line"].get<int>(), extracted[i]["line"].get<int>() + 3);
    EXPECT_EQ(embedded[i]["column"].get<int>(), extracted[i]["column"].get<int>() + 3);
  }
}

TEST(EmbeddedLint, PageScriptsPointIntoThePage) {
  const auto j = lint_json({kSamples + "lighted_page.html"});
  const auto& d = j["diagnostics"];
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0]["rule"], "unclamped-dot");
  EXPECT_EQ(d[0]["line"], 14);
  EXPECT_EQ(d[1]["severity"], "note");
  EXPECT_EQ(d[1]["line"], 35);
  EXPECT_EQ(j["summary"]["files"], 1);
}

TEST(EmbeddedLint, LinkPairsAFilesVertexShaderWithTheFragmentShaderAfterIt) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/pair.js",
             "const vs = 'attribute vec4 p;\\nvarying vec3 v_C;\\n' +\n"
             "  'void main() { v_C = p.xyz; gl_Position = p; }';\n"
             "const fs = `precision mediump float;\n"
             "varying vec4 v_C;\n"
             "void main() { gl_FragColor = v_C; }`;\n");
  const auto run = run_cli({"lint", "--link", "--no-source", dir + "/pair.js"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find(dir + "/pair.js:4:14: error: varying 'v_C' is vec4 here but vec3 in " +
                         dir + "/pair.js:1:12"),
            std::string::npos)
      << run.err;
  const auto alone = run_cli({"lint", "--no-source", dir + "/pair.js"});
  EXPECT_EQ(alone.exit_code, 0) << alone.err;
}

TEST(EmbeddedLint, AFileWithoutShadersGetsANoteAndPasses) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/app.js", "console.log('void main is not here');\n");
  const auto run = run_cli({"lint", dir + "/app.js"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.err.find("note: no GLSL shader found in this file"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("1 file checked"), std::string::npos);
}

TEST(EmbeddedLint, AShaderOfNoKnownStageNeedsS) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/s.js", "const source = 'precision mediump float;\\nvoid main() {}';\n");
  const auto run = run_cli({"lint", dir + "/s.js"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(dir + "/s.js:1:16: error: cannot tell this shader's stage"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run_cli({"lint", "-S", "frag", dir + "/s.js"}).exit_code, 0);
}

TEST(EmbeddedLint, DirectoriesTakeScriptsOnlyThroughInclude) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/a.frag",
             "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n");
  write_file(dir + "/b.js", "var FSHADER = 'void main() { gl_FragColor = vec4(1.0); }';\n");
  const auto plain = run_cli({"lint", dir});
  EXPECT_NE(plain.err.find("1 file checked"), std::string::npos) << plain.err;
  const auto with_js = run_cli({"lint", "--include", "*.js", dir});
  EXPECT_NE(with_js.err.find("2 files checked"), std::string::npos) << with_js.err;
  EXPECT_NE(with_js.err.find("b.js:1:16: warning"), std::string::npos) << with_js.err;
}

TEST(EmbeddedLint, SourceLinesOnlyInTextAndNotUnderNoSource) {
  const auto text = run_cli({"lint", kSamples + "LightedCube.js"});
  EXPECT_NE(text.err.find(" 15 |   '  float nDotL = dot(u_LightDirection, normal);\\n' +\n"
                          "    |                    ^" +
                          std::string(28, '~') + "\n"),
            std::string::npos)
      << text.err;
  const auto plain = run_cli({"lint", "--no-source", kSamples + "LightedCube.js"});
  EXPECT_EQ(plain.err.find(" | "), std::string::npos) << plain.err;
  const auto json = run_cli({"lint", "--format", "json", kSamples + "LightedCube.js"});
  EXPECT_EQ(json.out.find(" | "), std::string::npos);
  EXPECT_TRUE(json.err.empty());
}

TEST(EmbeddedCompile, SChoosesTheShaderOfAFile) {
  const std::string dir = make_temp_dir();
  const auto both = run_cli({"compile", kSamples + "LightedCube.js", "-o", dir + "/x.spv"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("holds 2 shaders"), std::string::npos) << both.err;
  const auto vertex =
      run_cli({"compile", "-S", "vert", kSamples + "LightedCube.js", "-o", dir + "/x.spv"});
  EXPECT_EQ(vertex.exit_code, 0) << vertex.err;
  EXPECT_GT(read_file(dir + "/x.spv").size(), 20u);
}

TEST(EmbeddedReflect, ListsAFilesShadersAndTheirProgram) {
  const auto run = run_cli({"reflect", "--format", "json", kSamples + "lighted_page.html"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["shaders"].size(), 3u);
  EXPECT_EQ(j["programs"].size(), 1u);
}

TEST(EmbeddedValidate, IncludeTakesADirectorysScriptsAsPrograms) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/LightedCube.js",
             read_file(SHADECHECK_SOURCE_DIR "/" + kSamples + "LightedCube.js"));
  const auto without = run_cli({"validate", "--format", "json", dir});
  EXPECT_TRUE(nlohmann::json::parse(without.out)["programs"].empty());
  const auto with = run_cli({"validate", "--format", "json", "--include", "*.js", dir});
  EXPECT_EQ(with.exit_code, 0) << with.err;
  const auto j = nlohmann::json::parse(with.out);
  ASSERT_EQ(j["programs"].size(), 1u);
  EXPECT_EQ(j["programs"][0]["program"], "LightedCube.js");
  EXPECT_EQ(j["programs"][0]["warnings"], 2);
  EXPECT_EQ(j["diagnostics"][0]["file"], dir + "/LightedCube.js");
  EXPECT_EQ(j["diagnostics"][0]["line"], 10);
}

TEST(Preprocessor, DefinesUndefinesAndIncludesFromTheCommandLine) {
  const std::string lit = kSamples + "include/lit.frag";
  const auto none = run_cli({"lint", "--no-source", "--allow-include", lit});
  EXPECT_NE(none.err.find("'AMBIENT_SCALE': undeclared identifier"), std::string::npos);
  EXPECT_NE(none.err.find(kSamples + "include/chunks/lambert.glsl:3:52: error: 'u_Strength'"),
            std::string::npos)
      << none.err;
  const auto defined = run_cli({"lint", "--no-source", "--allow-include", "-D", "AMBIENT_SCALE=0.8",
                                "-D", "u_Strength=1.0", lit});
  EXPECT_EQ(defined.exit_code, 0) << defined.err;
  const auto undefined = run_cli({"lint", "--no-source", "--allow-include", "-DAMBIENT_SCALE=0.8",
                                  "-D", "u_Strength=1.0", "-U", "AMBIENT_SCALE", lit});
  EXPECT_EQ(undefined.exit_code, 1) << undefined.err;
  const auto bad = run_cli({"lint", "-D", "1X", lit});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("-D takes NAME or NAME=VALUE"), std::string::npos) << bad.err;
}

TEST(Preprocessor, IncludeFoldersAndShadersInScripts) {
  const std::string dir = make_temp_dir();
  std::filesystem::create_directories(dir + "/chunks");
  write_file(dir + "/chunks/light.glsl", "uniform vec3 u_L;\n");
  write_file(dir + "/app.js",
             "var FSHADER_SOURCE =\n"
             "  '#extension GL_GOOGLE_include_directive : enable\\n' +\n"
             "  'precision mediump float;\\n' +\n"
             "  '#include <light.glsl>\\n' +\n"
             "  'void main() { gl_FragColor = vec4(u_L, 1.0) * missing; }\\n';\n");
  const auto unresolved = run_cli({"lint", "--no-source", "--allow-include", dir + "/app.js"});
  EXPECT_EQ(unresolved.exit_code, 2);
  EXPECT_NE(unresolved.err.find(dir + "/app.js:4:4: error: cannot find the included file"),
            std::string::npos)
      << unresolved.err;
  const auto resolved =
      run_cli({"lint", "--no-source", "--allow-include", "-I", dir + "/chunks", dir + "/app.js"});
  EXPECT_EQ(resolved.exit_code, 1);
  EXPECT_NE(resolved.err.find(dir + "/app.js:5:50: error: 'missing': undeclared identifier"),
            std::string::npos)
      << resolved.err;
}

// Browsers have no #include: under the WebGL targets each directive read is an error, and the
// included text is still checked; --allow-include and the other targets accept it.
TEST(Preprocessor, IncludeIsRefusedUnderWebGLUnlessAllowed) {
  const std::string lit = kSamples + "include/lit.frag";
  const auto refused =
      run_cli({"lint", "--no-source", "-D", "AMBIENT_SCALE=0.8", "-D", "u_Strength=1.0", lit});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find(lit + ":3:1: error: #include is not part of WebGL"), std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("[webgl-include]"), std::string::npos);
  for (const std::vector<std::string>& accepted :
       {std::vector<std::string>{"--allow-include"}, {"--target", "gles2"}}) {
    std::vector<std::string> args{"lint", "--no-source",   "-D", "AMBIENT_SCALE=0.8",
                                  "-D",   "u_Strength=1.0"};
    args.insert(args.end(), accepted.begin(), accepted.end());
    args.push_back(lit);
    const auto run = run_cli(args);
    EXPECT_EQ(run.exit_code, 0) << accepted[0] << ": " << run.err;
  }
}

}  // namespace
}  // namespace shadecheck::test
