#include <gtest/gtest.h>

#include "report/render.h"
#include "validator/glslang_messages.h"

namespace shadecheck::validator {
namespace {

TEST(GlslangMessages, ParsesLineAndFindsTheColumnOfTheQuotedToken) {
  const SourceFile src{"s.frag",
                       "precision mediump float;\nvoid main() {\n  gl_FragColor = vec4(foo);\n}\n",
                       Stage::Fragment};
  Diagnostics diags;
  adapt_glslang_log(
      "ERROR: s.frag:3: 'foo' : undeclared identifier \nERROR: 1 compilation errors.  No code "
      "generated.\n",
      src, diags);
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(format_diagnostic(diags.items()[0]),
            "s.frag:3:23: error: 'foo': undeclared identifier [glsl-compile]");
}

TEST(GlslangMessages, RuleIdsFollowTheMessageKind) {
  EXPECT_EQ(rule_for_glslang_message("while loops not available"), "appendix-a-loop");
  EXPECT_EQ(rule_for_glslang_message("Non-constant-index-expression"), "appendix-a-index");
  EXPECT_EQ(
      rule_for_glslang_message("required extension not requested: GL_OES_standard_derivatives"),
      "webgl-extension-gated");
  EXPECT_EQ(rule_for_glslang_message("syntax error"), "glsl-compile");
}

TEST(DiagnosticFormat, LeavesOutWhatIsNotKnown) {
  EXPECT_EQ(format_diagnostic({Severity::Warning, "a.vert", 0, 0, "r", "m"}),
            "a.vert: warning: m [r]");
  EXPECT_EQ(format_diagnostic({Severity::Error, "a.vert", 4, 0, "", "m"}), "a.vert:4: error: m");
}

TEST(Diagnostics, SortByFileLineColumnKeepingInsertionOrder) {
  Diagnostics d;
  d.error("b", 1, 1, "x", "1");
  d.error("a", 2, 1, "x", "2");
  d.error("a", 2, 1, "x", "3");
  d.error("a", 1, 5, "x", "4");
  d.sort();
  std::string order;
  for (const auto& i : d.items()) order += i.message;
  EXPECT_EQ(order, "4231");
}

}  // namespace
}  // namespace shadecheck::validator
