// #include read only where the preprocessor reads the lines (validator::preprocess with
// validator::ConditionalGroups): under a group not taken it stays as written, and include
// guards stop a file from being read again.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "validator/conditionals.h"
#include "shader_folder.h"
#include "validator/source.h"

namespace shadecheck::validator {
namespace {

namespace fs = std::filesystem;

using IncludeConditionals = ShaderFolder;

constexpr const char* kEnable = "#extension GL_GOOGLE_include_directive : enable\n";

TEST_F(IncludeConditionals, AnIncludeUnderAGroupNotTakenIsNotRead) {
  const std::string text = std::string(kEnable) +
                           "#if 0\n#include \"missing.glsl\"\n#endif\n"
                           "#ifdef NOT_DEFINED\n#include \"missing.glsl\"\n#else\n"
                           "// else\n#endif\nvoid main() {}\n";
  SourceFile source(write("top.frag", text), text, Stage::Fragment);
  Diagnostics diags;
  ASSERT_TRUE(preprocess(source, {}, diags)) << diags.items()[0].message;
  EXPECT_NE(source.text.find("#include \"missing.glsl\""), std::string::npos);

  // The same directive where the group is taken is read, and the missing file refused.
  PreprocessOptions options;
  options.macros.push_back(*parse_define("NOT_DEFINED"));
  SourceFile taken(source.path, text, Stage::Fragment);
  Diagnostics refused;
  EXPECT_FALSE(preprocess(taken, options, refused));
  ASSERT_EQ(refused.items().size(), 1u);
  EXPECT_EQ(refused.items()[0].line, 6);
}

TEST_F(IncludeConditionals, IncludeGuardsStopACycle) {
  write("guarded.glsl",
        "#ifndef GUARDED\n#define GUARDED\n#include \"guarded.glsl\"\nfloat f() { return 1.0; "
        "}\n#endif\n");
  const std::string text =
      std::string(kEnable) + "#include \"guarded.glsl\"\n#include \"guarded.glsl\"\n";
  SourceFile source(write("top.frag", text), text, Stage::Fragment);
  Diagnostics diags;
  ASSERT_TRUE(preprocess(source, {}, diags)) << diags.items()[0].message;
  // Read where the guard is not yet defined; copied, but in a group not taken, elsewhere.
  EXPECT_NE(source.text.find("float f()"), std::string::npos);
  // Unguarded, the same self-include is still a cycle.
  write("bare.glsl", "#include \"bare.glsl\"\n");
  const std::string bare = std::string(kEnable) + "#include \"bare.glsl\"\n";
  SourceFile cyclic(write("bare_top.frag", bare), bare, Stage::Fragment);
  Diagnostics refused;
  EXPECT_FALSE(preprocess(cyclic, {}, refused));
  ASSERT_EQ(refused.items().size(), 1u);
  EXPECT_NE(refused.items()[0].message.find("cycle"), std::string::npos);
}

TEST(Conditionals, GroupsFollowTheMacros) {
  ConditionalGroups groups;
  groups.define("A", "2");
  groups.define("B", "A * 3");
  groups.define("F", "x", true);
  EXPECT_EQ(groups.evaluate("B == 6 && defined(A) && !defined C"), 1);
  EXPECT_EQ(groups.evaluate("(1 << 4) + 0x10 - 010 / 2 % 3"), 31);
  EXPECT_EQ(groups.evaluate("UNKNOWN"), 0);
  EXPECT_FALSE(groups.evaluate("F(1)").has_value());  // a function-like macro: not evaluated
  EXPECT_FALSE(groups.evaluate("1 +").has_value());
  EXPECT_FALSE(groups.evaluate("1 / 0").has_value());

  groups.directive("if", " B > 5 // six");
  EXPECT_TRUE(groups.active());
  groups.directive("if", " 0");
  EXPECT_FALSE(groups.active());
  groups.directive("define", " C 1");  // not read: C stays undefined
  groups.directive("elif", " 1");
  EXPECT_TRUE(groups.active());
  groups.directive("else", "");
  EXPECT_FALSE(groups.active());
  groups.directive("endif", "");
  EXPECT_TRUE(groups.active());
  EXPECT_FALSE(groups.defined("C"));
  groups.directive("undef", " A");
  EXPECT_FALSE(groups.defined("A"));
  groups.directive("ifndef", " A");
  EXPECT_TRUE(groups.active());
  groups.directive("endif", "");
}

TEST(Conditionals, AnIfNestedInAGroupNotTakenIsNotTaken) {
  ConditionalGroups groups;
  groups.directive("if", "0");
  groups.directive("if", "1");
  EXPECT_FALSE(groups.active());
  groups.directive("else", "");
  EXPECT_FALSE(groups.active());
  groups.directive("endif", "");
  groups.directive("else", "");
  EXPECT_TRUE(groups.active());
}

}  // namespace
}  // namespace shadecheck::validator
