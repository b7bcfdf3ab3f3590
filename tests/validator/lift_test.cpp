#include <gtest/gtest.h>

#include "validator/lift.h"

namespace shadecheck::validator {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    auto end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

TEST(Lift, VertexShaderKeywords) {
  const SourceFile src{"a.vert",
                       "attribute vec4 a_Position;\nvarying vec4 v_Color;\nvoid main() {}\n",
                       Stage::Vertex};
  const auto lifted = lift_to_es310(src);
  EXPECT_EQ(lifted.text,
            "#version 310 es\n#line 1\nin vec4 a_Position;\nout vec4 v_Color;\nvoid main() {}\n");
}

TEST(Lift, FragmentOutputAndTextureLookupsKeepLineNumbers) {
  const SourceFile src{
      "a.frag",
      "#version 100\n#extension GL_OES_standard_derivatives : enable\nprecision mediump float;\n"
      "varying vec2 v_Uv;\nuniform sampler2D u_T;\nvoid main() { gl_FragColor = texture2D(u_T, "
      "v_Uv); }\n",
      Stage::Fragment};
  const auto lines = lines_of(lift_to_es310(src).text);
  ASSERT_EQ(lines.size(), 8u);
  EXPECT_EQ(lines[0], "#version 310 es");
  EXPECT_EQ(lines[1], "layout(location = 0) out mediump vec4 shadecheck_FragColor;");
  EXPECT_EQ(lines[2], "#line 2");
  EXPECT_EQ(lines[3], "");  // the promoted extension's directive, emptied
  EXPECT_EQ(lines[5], "in vec2 v_Uv;");
  EXPECT_EQ(lines[7], "void main() { shadecheck_FragColor = texture(u_T, v_Uv); }");
}

TEST(Lift, RenamesWordsThatEs310Reserves) {
  const SourceFile src{"a.frag",
                       "precision mediump float;\nfloat sample = 1.0;\nvoid main() { gl_FragColor "
                       "= vec4(sample); }\n",
                       Stage::Fragment};
  const auto lifted = lift_to_es310(src);
  EXPECT_NE(lifted.text.find("float sample_ = 1.0;"), std::string::npos);
  EXPECT_EQ(lifted.renamed.at("sample_"), "sample");
}

}  // namespace
}  // namespace shadecheck::validator
