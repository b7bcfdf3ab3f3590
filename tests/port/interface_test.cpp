// Interface preservation, checked here independently of port.cpp's own comparison: the
// original is reflected by validator::reflect_shader, the ported text is reflected afresh by
// glslang for its target (lint_shader's facts), and every statically used attribute, uniform
// and varying must be there with the same name, storage and type (and precision on ES
// targets). Text checks pin what host code and readers rely on: loose uniforms, no renaming
// fix-ups, no extensions, no explicit locations but the colour output's.
#include <regex>

#include <gtest/gtest.h>

#include "chapter.h"
#include "validator/linter.h"
#include "validator/reflect.h"

namespace shadecheck::test {
namespace {

using validator::PortTarget;
using validator::Stage;

validator::ShaderInterface reflect_port(const validator::PortedShader& port) {
  validator::LintOptions options;
  options.target = validator::is_es(port.target) ? validator::Target::GLES2 : validator::Target::GL;
  const validator::SourceFile text{port.path, port.text, port.stage};
  const auto result = validator::lint_shader(text, options);
  EXPECT_TRUE(result.facts.has_value()) << port.text;
  return result.facts ? result.facts->interface : validator::ShaderInterface {};
}

void expect_same_interface(const validator::SourceFile& source,
                           const validator::PortedShader& port) {
  Diagnostics diags;
  const auto original = validator::reflect_shader(source, diags);
  ASSERT_TRUE(original.has_value());
  const auto ported = reflect_port(port);
  int used = 0;
  for (const auto& v : original->variables) {
    if (!v.statically_used) continue;
    ++used;
    const auto* p = ported.find(v.storage, v.name);
    ASSERT_NE(p, nullptr) << to_string(v.storage) << " " << v.name << " missing in\n" << port.text;
    EXPECT_EQ(p->type, v.type) << v.name;
    EXPECT_TRUE(p->statically_used) << v.name;
    if (validator::is_es(port.target)) {
      EXPECT_EQ(p->precision, v.precision) << v.name << " in\n" << port.text;
    }
    if (v.storage == validator::Storage::Uniform) {
      // Loose, by its own name: getUniformLocation("u_LightColor") finds it.
      const std::regex loose("\nuniform (highp |mediump |lowp )?" + v.type + " " + v.name + ";\n");
      EXPECT_TRUE(std::regex_search(port.text, loose)) << v.name << " is not a loose uniform in\n"
                                                       << port.text;
    }
  }
  EXPECT_GT(used, 0);
  for (const auto& p : ported.variables) {
    if (p.name.starts_with("anon@") || p.name == port.frag_color) continue;
    EXPECT_NE(original->find(p.storage, p.name), nullptr) << "the port adds " << p.name;
  }
  EXPECT_EQ(port.text.find("_RESERVED_IDENTIFIER_FIXUP"), std::string::npos);
  EXPECT_EQ(port.text.find("#extension"), std::string::npos) << port.text;
  EXPECT_EQ(port.text.find("binding"), std::string::npos) << port.text;
  EXPECT_EQ(port.text.find("shadecheck_Frag"), std::string::npos) << port.text;
  std::size_t locations = 0;
  for (auto at = port.text.find("location ="); at != std::string::npos;
       at = port.text.find("location =", at + 1))
    ++locations;
  const bool has_out =
      port.stage == Stage::Fragment && port.frag_color == std::string(validator::kPortFragColor);
  EXPECT_EQ(locations, has_out ? 1u : 0u) << port.text;
  if (port.stage == Stage::Fragment) {
    const bool legacy = port.target == PortTarget::Glsl120 || port.target == PortTarget::Essl100;
    EXPECT_EQ(port.frag_color, legacy ? "gl_FragColor" : "fragColor");
    if (legacy) {
      EXPECT_TRUE(ported.writes_frag_color);
    } else {
      EXPECT_NE(port.text.find("layout(location = 0) out vec4 fragColor;"), std::string::npos)
          << port.text;
    }
  }
}

class PortInterface : public ::testing::TestWithParam<PortCase> {};

void check_program(const PortCase& c, validator::Optimization optimization) {
  const auto vs = load_chapter_shader(c.second, Stage::Vertex);
  const auto fs = load_chapter_shader(c.second, Stage::Fragment);
  validator::PortOptions options;
  options.target = c.first;
  options.optimization = optimization;
  Diagnostics diags;
  const auto program = validator::port_program(vs, fs, options, diags);
  ASSERT_TRUE(program.has_value()) << [&] {
    std::string all;
    for (const auto& d : diags.items()) all += d.message + " [" + d.rule + "]\n";
    return all;
  }();
  EXPECT_TRUE(diags.empty());
  expect_same_interface(vs, program->vertex);
  expect_same_interface(fs, program->fragment);
  // The program's own interface: the varyings the fragment port reads, the vertex port writes.
  // The reflections are kept: find() points into them (ASan caught a pointer into a temporary).
  const auto fragment_interface = reflect_port(program->fragment);
  const auto vertex_interface = reflect_port(program->vertex);
  for (const auto& v : fragment_interface.variables) {
    if (v.storage != validator::Storage::Varying || v.name == program->fragment.frag_color ||
        !v.statically_used)
      continue;
    const auto* out = vertex_interface.find(validator::Storage::Varying, v.name);
    ASSERT_NE(out, nullptr) << v.name;
    EXPECT_EQ(out->type, v.type);
    EXPECT_TRUE(out->statically_written) << v.name;
  }
}

TEST_P(PortInterface, KeptUnoptimised) { check_program(GetParam(), validator::Optimization::None); }
TEST_P(PortInterface, KeptOptimised) {
  check_program(GetParam(), validator::Optimization::Performance);
}

INSTANTIATE_TEST_SUITE_P(Chapter, PortInterface, ::testing::ValuesIn(all_port_cases()),
                         port_case_test_name);

// Desktop ports say in a comment which precision qualifiers were dropped; ES ports keep them.
TEST(PortPrecision, DesktopHeaderNamesWhatWasDropped) {
  const auto fs = load_chapter_shader("PointLightedCube_perFragment", Stage::Fragment);
  Diagnostics diags;
  validator::PortOptions options;
  options.target = PortTarget::Glsl330;
  const auto port = validator::port_shader(fs, options, diags);
  ASSERT_TRUE(port.has_value());
  EXPECT_NE(
      port->text.find(
          "// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;\n"
          "//   mediump: u_LightColor, u_LightPosition, u_AmbientLight, v_Normal, v_Position, "
          "v_Color\n"),
      std::string::npos)
      << port->text;
  EXPECT_EQ(port->text.find("mediump", port->text.find("\n\n")), std::string::npos)
      << "no qualifier in the code";
  options.target = PortTarget::Essl300;
  const auto es = validator::port_shader(fs, options, diags);
  ASSERT_TRUE(es.has_value());
  EXPECT_NE(es->text.find("\nprecision mediump float;\n"), std::string::npos) << es->text;
  EXPECT_EQ(es->text.find("highp"), std::string::npos) << es->text;
}

// A highp fragment shader stays highp on ES targets (the default statement follows the source).
TEST(PortPrecision, HighpStaysHighp) {
  const validator::SourceFile fs{
      "hp.frag",
      "precision highp float;\nuniform vec3 u_Color;\nvarying mediump vec3 v_Tint;\n"
      "void main() { gl_FragColor = vec4(u_Color * v_Tint, 1.0); }\n",
      Stage::Fragment};
  Diagnostics diags;
  validator::PortOptions options;
  options.target = PortTarget::Essl100;
  const auto port = validator::port_shader(fs, options, diags);
  ASSERT_TRUE(port.has_value());
  EXPECT_NE(port->text.find("precision highp float;"), std::string::npos) << port->text;
  EXPECT_NE(port->text.find("varying mediump vec3 v_Tint;"), std::string::npos) << port->text;
  EXPECT_EQ(port->interface.find(validator::Storage::Uniform, "u_Color")->precision, "highp");
}

}  // namespace
}  // namespace shadecheck::test

namespace shadecheck::test {
namespace {

// SPIR-V knows one reduced precision; lowp comes back from the source's declarations, on ES
// targets. The extension the shader needs stays on ES 1.00 and goes where the target has it built
// in.
TEST(PortPrecision, LowpAndNeededExtensionsSurvive) {
  Diagnostics diags;
  auto source = validator::load_source(
      std::string(SHADECHECK_SOURCE_DIR) + "/tests/port/inputs/textured.frag", std::nullopt, diags);
  ASSERT_TRUE(source.has_value());
  for (const auto target : all_targets()) {
    SCOPED_TRACE(std::string(validator::to_string(target)));
    validator::PortOptions options;
    options.target = target;
    const auto port = validator::port_shader(*source, options, diags);
    ASSERT_TRUE(port.has_value());
    const bool es = validator::is_es(target);
    EXPECT_EQ(port->text.find("uniform lowp sampler2D u_Sampler;") != std::string::npos, es)
        << port->text;
    EXPECT_EQ(port->text.find("uniform lowp vec4 u_Tint;") != std::string::npos, es) << port->text;
    EXPECT_EQ(
        port->text.find("#extension GL_OES_standard_derivatives : require") != std::string::npos,
        target == PortTarget::Essl100)
        << port->text;
    EXPECT_EQ(reflect_port(*port).find(validator::Storage::Uniform, "u_Sampler")->precision,
              es ? "lowp" : "");
  }
  EXPECT_FALSE(diags.has_errors());
}

}  // namespace
}  // namespace shadecheck::test
