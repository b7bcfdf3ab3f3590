// Finding the GLSL in JavaScript, TypeScript and HTML, and mapping it back to the host file.
#include <chrono>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "sources/host_file.h"

namespace shadecheck::sources {
namespace {

std::string sample(const std::string& name) {
  std::ifstream in(std::string(SHADECHECK_SOURCE_DIR) + "/tests/sources/samples/" + name,
                   std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The host position of the shader's byte at line:column of its own text.
HostPosition host_of(const EmbeddedShader& shader, int line, int column) {
  std::size_t offset = 0;
  for (int l = 1; l < line; ++l) offset = shader.text.find('\n', offset) + 1;
  return shader.map.at(offset + static_cast<std::size_t>(column - 1));
}

TEST(Extract, ConcatenatedStringsAreTheShaderTheyBuild) {
  const auto found = extract_shaders(sample("LightedCube.js"), HostKind::JavaScript);
  ASSERT_EQ(found.shaders.size(), 2u);
  EXPECT_EQ(found.shaders[0].text, sample("LightedCube.vert"));
  EXPECT_EQ(found.shaders[1].text, sample("LightedCube.frag"));
  EXPECT_EQ(found.shaders[0].stage, ShaderStage::Vertex);
  EXPECT_EQ(found.shaders[0].stage_reason, "the name VSHADER_SOURCE");
  EXPECT_EQ(found.shaders[1].stage, ShaderStage::Fragment);
  EXPECT_TRUE(found.skipped.empty());
  // "float nDotL" is line 12, column 3 of the shader; in the file, line 15, column 6.
  const auto at = host_of(found.shaders[0], 12, 3);
  EXPECT_EQ(at.line, 15);
  EXPECT_EQ(at.column, 6);
  EXPECT_EQ(found.shaders[0].start.line, 4);
}

TEST(Extract, EscapesAreDecodedAndMappedToWhereTheyAreWritten) {
  const std::string js = "const vs = 'void main() {\\n\\tgl_Position = vec4(\\x31.0);\\n}';\n";
  const auto found = extract_shaders(js, HostKind::JavaScript);
  ASSERT_EQ(found.shaders.size(), 1u);
  const auto& s = found.shaders[0];
  EXPECT_EQ(s.text, "void main() {\n\tgl_Position = vec4(1.0);\n}");
  // The tab is the escape at column 28; gl_Position follows it at column 30.
  EXPECT_EQ(host_of(s, 2, 1).column, 28);
  EXPECT_EQ(host_of(s, 2, 2).column, 30);
  // The 1 from \x31 stands at the escape (column 49); ".0" after it.
  EXPECT_EQ(host_of(s, 2, 20).column, 48);
  EXPECT_EQ(host_of(s, 2, 21).column, 49);
  EXPECT_EQ(host_of(s, 2, 22).column, 53);
}

TEST(Extract, TemplatesTaggedMarkedAndJoined) {
  const std::string js =
      "const a = glsl`void main() { gl_FragColor = vec4(1.0); }`;\n"
      "const b = /* glsl: vertex */ `attribute vec4 p;\n"
      "void main() { gl_Position = p; }`;\n"
      "// glsl: fragment\n"
      "material.source = [\n"
      "  'precision mediump float;',\n"
      "  'void main() { gl_FragColor = vec4(0.0); }',\n"
      "].join('\\n');\n";
  const auto found = extract_shaders(js, HostKind::JavaScript);
  ASSERT_EQ(found.shaders.size(), 3u);
  EXPECT_EQ(found.shaders[0].text, "void main() { gl_FragColor = vec4(1.0); }");
  EXPECT_EQ(found.shaders[0].stage, ShaderStage::Fragment);
  EXPECT_EQ(found.shaders[1].stage, ShaderStage::Vertex);
  EXPECT_EQ(found.shaders[1].stage_reason, "the marker comment");
  EXPECT_EQ(host_of(found.shaders[1], 2, 1).line, 3);
  EXPECT_EQ(host_of(found.shaders[1], 2, 1).column, 1);
  EXPECT_EQ(found.shaders[2].text,
            "precision mediump float;\nvoid main() { gl_FragColor = vec4(0.0); }");
  EXPECT_EQ(found.shaders[2].stage_reason, "the marker comment");
  EXPECT_EQ(host_of(found.shaders[2], 2, 1).line, 7);
  EXPECT_EQ(host_of(found.shaders[2], 2, 1).column, 4);
}

TEST(Extract, StringsThatAreNotGlslAreLeftAlone) {
  const std::string js =
      "const msg = 'Failed to intialize shaders.';\n"
      "const html = `<p>void</p>`;\n"
      "const prose = 'call main() to start';\n";
  const auto found = extract_shaders(js, HostKind::JavaScript);
  EXPECT_TRUE(found.shaders.empty());
  EXPECT_TRUE(found.skipped.empty());
}

TEST(Extract, ValuesKnownOnlyAtRunTimeAreListedAsSkipped) {
  const std::string js =
      "const n = 4;\n"
      "const fs = `precision mediump float;\n"
      "void main() { gl_FragColor = vec4(${n}.0); }`;\n"
      "const vs = 'attribute vec4 p;' + CHUNK + 'void main() { gl_Position = p; }';\n"
      "const other = `${x} is not a shader`;\n";
  const auto found = extract_shaders(js, HostKind::JavaScript);
  EXPECT_TRUE(found.shaders.empty());
  ASSERT_EQ(found.skipped.size(), 2u);
  EXPECT_EQ(found.skipped[0].at.line, 3);
  EXPECT_EQ(found.skipped[0].at.column, 35);
  EXPECT_NE(found.skipped[0].reason.find("${}"), std::string::npos);
  EXPECT_EQ(found.skipped[1].at.line, 4);
  EXPECT_EQ(found.skipped[1].at.column, 34);
  EXPECT_NE(found.skipped[1].reason.find("CHUNK"), std::string::npos);
}

TEST(Extract, TypeScriptAndThreeJsStyleProperties) {
  const std::string ts =
      "const material = new THREE.ShaderMaterial({\n"
      "  uniforms: { time: { value: 1.0 } } as Record<string, unknown>,\n"
      "  vertexShader: `void main() { gl_Position = vec4(0.0); }`,\n"
      "  fragmentShader: `void main() { gl_FragColor = vec4(1.0); }` as string,\n"
      "});\n"
      "class Pass { private readonly fs: string = 'void main() { gl_FragColor = vec4(0.0); }'; }\n";
  const auto found = extract_shaders(ts, HostKind::TypeScript);
  ASSERT_EQ(found.shaders.size(), 3u);
  EXPECT_EQ(found.shaders[0].name, "vertexShader");
  EXPECT_EQ(found.shaders[0].stage, ShaderStage::Vertex);
  EXPECT_EQ(found.shaders[1].name, "fragmentShader");
  EXPECT_EQ(found.shaders[1].stage, ShaderStage::Fragment);
  EXPECT_EQ(found.shaders[2].name, "fs");
  EXPECT_EQ(found.shaders[2].stage, ShaderStage::Fragment);
  EXPECT_TRUE(found.problems.empty());
}

TEST(Extract, ScriptElementsAndInlineScriptsOfAPage) {
  const auto found = extract_shaders(sample("lighted_page.html"), HostKind::Html);
  ASSERT_EQ(found.shaders.size(), 3u);
  EXPECT_EQ(found.shaders[0].name, "shader-vs");
  EXPECT_EQ(found.shaders[0].stage, ShaderStage::Vertex);
  EXPECT_EQ(found.shaders[0].stage_reason, "the script type x-shader/x-vertex");
  EXPECT_EQ(found.shaders[1].stage, ShaderStage::Fragment);
  EXPECT_EQ(found.shaders[2].name, "pickingFragment");
  EXPECT_EQ(found.shaders[2].stage, ShaderStage::Fragment);
  // "float nDotL" stands at line 14, column 3 of the page.
  const auto& vs = found.shaders[0];
  const auto line = vs.text.find("  float nDotL");
  ASSERT_NE(line, std::string::npos);
  EXPECT_EQ(vs.map.at(line + 2).line, 14);
  EXPECT_EQ(vs.map.at(line + 2).column, 3);
  EXPECT_EQ(host_of(found.shaders[2], 2, 1).line, 31);
  ASSERT_EQ(found.skipped.size(), 1u);
  EXPECT_EQ(found.skipped[0].at.line, 35);
}

TEST(Extract, ScriptsOfATypeNoBrowserRunsHoldShadersThatDefineMain) {
  const std::string html =
      "<script id=\"vertex-shader-2d\" type=\"notjs\">\n"
      "attribute vec4 a_position;\nvoid main() { gl_Position = a_position; }\n</script>\n"
      "<script type=\"application/json\">{\"void\": \"main\"}</script>\n"
      "<script id=\"fragment-shader-2d\" type=\"notjs\">\n"
      "precision mediump float;\nvoid main() { gl_FragColor = vec4(1); }\n</script>\n";
  const auto found = extract_shaders(html, HostKind::Html);
  ASSERT_EQ(found.shaders.size(), 2u);
  EXPECT_EQ(found.shaders[0].stage, ShaderStage::Vertex);
  EXPECT_EQ(found.shaders[0].stage_reason, "the id vertex-shader-2d");
  EXPECT_EQ(found.shaders[1].stage, ShaderStage::Fragment);
  EXPECT_EQ(found.shaders[1].start.line, 6);
}

TEST(Extract, BrokenInputYieldsWhatParsesAndNeverThrows) {
  const std::string js =
      "var VSHADER = 'void main() { gl_Position = vec4(0.0); }';\n)))}{ var x = '";
  const auto found = extract_shaders(js, HostKind::JavaScript);
  EXPECT_EQ(found.shaders.size(), 1u);
  EXPECT_FALSE(found.problems.empty());
  for (const std::string& bytes :
       {std::string("<script type='x-shader/x-vertex'>"), std::string("<<<script>`"),
        std::string(1, '\0'), std::string("\xff\xfe<script>'void main(", 27)}) {
    EXPECT_NO_THROW(extract_shaders(bytes, HostKind::Html));
    EXPECT_NO_THROW(extract_shaders(bytes, HostKind::JavaScript));
  }
}

// A kilobyte of unbalanced quotes and template literals (found by fuzz_sources) on which
// tree-sitter's error recovery runs for minutes: the parser is stopped at its budget, and the
// file says it was not checked rather than that it holds no shader.
TEST(Extract, AScriptTheParserCannotFinishIsRefusedWithinItsBudget) {
  std::ifstream in(
      std::string(SHADECHECK_SOURCE_DIR) + "/fuzz/regressions/sources/parser-gives-up.ts",
      std::ios::binary);
  ASSERT_TRUE(in);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  // fuzz_sources hands the first byte to pick the kind; the rest is the script.
  const std::string script = bytes.str().substr(1);
  const auto start = std::chrono::steady_clock::now();
  const auto found = extract_shaders(script, HostKind::TypeScript);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 10.0);
  ASSERT_EQ(found.problems.size(), 1u);
  EXPECT_TRUE(found.problems[0].gave_up);
  EXPECT_TRUE(found.shaders.empty());
}

}  // namespace
}  // namespace shadecheck::sources
