// How a shader's stage is told from the names and comments around it.
#include <gtest/gtest.h>

#include "sources/stage.h"

namespace shadecheck::sources {
namespace {

TEST(StageFromName, ReadsTheNamesSamplesUse) {
  EXPECT_EQ(stage_from_name("VSHADER_SOURCE"), ShaderStage::Vertex);
  EXPECT_EQ(stage_from_name("FSHADER_SOURCE"), ShaderStage::Fragment);
  EXPECT_EQ(stage_from_name("vsSource"), ShaderStage::Vertex);
  EXPECT_EQ(stage_from_name("fsSource"), ShaderStage::Fragment);
  EXPECT_EQ(stage_from_name("vertexShader"), ShaderStage::Vertex);
  EXPECT_EQ(stage_from_name("fragmentShader"), ShaderStage::Fragment);
  EXPECT_EQ(stage_from_name("shader-vs"), ShaderStage::Vertex);
  EXPECT_EQ(stage_from_name("2d-fragment-shader"), ShaderStage::Fragment);
  EXPECT_EQ(stage_from_name("PICK_FS"), ShaderStage::Fragment);
}

TEST(StageFromName, NamesNoStageWhenItSaysNoneOrBoth) {
  EXPECT_EQ(stage_from_name("source"), std::nullopt);
  EXPECT_EQ(stage_from_name("props"), std::nullopt);
  EXPECT_EQ(stage_from_name("vertexToFragment"), std::nullopt);
  EXPECT_EQ(stage_from_name(""), std::nullopt);
}

TEST(Marker, ReadsGlslCommentsAndNothingElse) {
  ASSERT_TRUE(parse_marker("/* glsl */"));
  EXPECT_EQ(parse_marker("/* glsl */")->stage, std::nullopt);
  EXPECT_EQ(parse_marker("/* glsl: vertex */")->stage, ShaderStage::Vertex);
  EXPECT_EQ(parse_marker("// glsl fragment")->stage, ShaderStage::Fragment);
  EXPECT_EQ(parse_marker("/*GLSL:frag*/")->stage, ShaderStage::Fragment);
  EXPECT_FALSE(parse_marker("// glsl is the shading language of WebGL"));
  EXPECT_FALSE(parse_marker("/* vertex */"));
}

TEST(ScriptType, TellsShadersFromScripts) {
  EXPECT_EQ(stage_from_script_type("x-shader/x-vertex"),
            std::optional<std::optional<ShaderStage>>(ShaderStage::Vertex));
  EXPECT_EQ(stage_from_script_type("x-shader/x-fragment"),
            std::optional<std::optional<ShaderStage>>(ShaderStage::Fragment));
  ASSERT_TRUE(stage_from_script_type("text/x-glsl"));
  EXPECT_EQ(*stage_from_script_type("text/x-glsl"), std::nullopt);
  EXPECT_FALSE(stage_from_script_type("text/javascript"));
  EXPECT_TRUE(is_javascript_type(""));
  EXPECT_TRUE(is_javascript_type("module"));
  EXPECT_TRUE(is_javascript_type(" Text/JavaScript "));
  EXPECT_FALSE(is_javascript_type("x-shader/x-vertex"));
  EXPECT_FALSE(is_javascript_type("application/json"));
}

TEST(StageFromOutputs, ReadsTheBuiltInsWritten) {
  EXPECT_EQ(stage_from_outputs("void main() { gl_Position = p; }"), ShaderStage::Vertex);
  EXPECT_EQ(stage_from_outputs("void main() { gl_FragColor = c; }"), ShaderStage::Fragment);
  EXPECT_EQ(stage_from_outputs("void main() { gl_FragData[0] = c; }"), ShaderStage::Fragment);
  EXPECT_EQ(stage_from_outputs("void main() { if (gl_Position == p) {} }"), std::nullopt);
}

}  // namespace
}  // namespace shadecheck::sources
