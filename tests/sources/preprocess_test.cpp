// -D, -U and #include (validator::preprocess), and diagnostics moved back to where their text
// was written (validator::map_to_origin).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "shader_folder.h"
#include "validator/source.h"

namespace shadecheck::validator {
namespace {

namespace fs = std::filesystem;

class Preprocess : public ShaderFolder {
 protected:
  void SetUp() override {
    ShaderFolder::SetUp();
    fs::create_directories(dir_ / "lib");
    fs::create_directories(dir_ / "sys");
  }
};

constexpr const char* kEnable = "#extension GL_GOOGLE_include_directive : enable\n";

TEST_F(Preprocess, IncludedLinesKeepTheirFileAndLine) {
  write("lib/a.glsl", "float a() { return 1.0; }\nfloat b() { return 2.0; }\n");
  const std::string top =
      write("top.frag", std::string(kEnable) + "#include \"lib/a.glsl\"\nvoid main() {}\n");
  SourceFile source(top, std::string(kEnable) + "#include \"lib/a.glsl\"\nvoid main() {}\n",
                    Stage::Fragment);
  Diagnostics diags;
  ASSERT_TRUE(preprocess(source, {}, diags)) << diags.items()[0].message;
  EXPECT_EQ(source.text,
            "\nfloat a() { return 1.0; }\nfloat b() { return 2.0; }\nvoid main() {}\n");
  Diagnostics found;
  found.error(top, 3, 7, "r", "in the included file");
  found.error(top, 4, 1, "r", "in the top file");
  map_to_origin(source, found);
  EXPECT_EQ(found.items()[0].file, (dir_ / "lib/a.glsl").string());
  EXPECT_EQ(found.items()[0].line, 2);
  EXPECT_EQ(found.items()[0].column, 7);
  EXPECT_EQ(found.items()[1].file, top);
  EXPECT_EQ(found.items()[1].line, 3);
}

TEST_F(Preprocess, QuotedNamesLookBesideTheFileThenInTheFolders) {
  write("sys/s.glsl", "// system\n");
  write("lib/l.glsl", "#include \"s.glsl\"\n");
  const std::string top = (dir_ / "top.frag").string();
  SourceFile source(top, std::string(kEnable) + "#include \"lib/l.glsl\"\n#include <s.glsl>\n",
                    Stage::Fragment);
  PreprocessOptions options;
  Diagnostics diags;
  EXPECT_FALSE(preprocess(source, options, diags));  // s.glsl is in no folder yet
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].file, (dir_ / "lib/l.glsl").string());
  EXPECT_EQ(diags.items()[0].rule, "input");
  options.include_dirs.push_back((dir_ / "sys").string());
  Diagnostics again;
  EXPECT_TRUE(preprocess(source, options, again));
  EXPECT_EQ(source.text, "\n// system\n// system\n");
}

TEST_F(Preprocess, CyclesAndDepthAreRefusedAtTheDirective) {
  write("a.glsl", "#include \"b.glsl\"\n");
  write("b.glsl", "\n#include \"a.glsl\"\n");
  const std::string top = (dir_ / "top.frag").string();
  SourceFile source(top, std::string(kEnable) + "#include \"a.glsl\"\n", Stage::Fragment);
  Diagnostics diags;
  EXPECT_FALSE(preprocess(source, {}, diags));
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].file, (dir_ / "b.glsl").string());
  EXPECT_EQ(diags.items()[0].line, 2);
  EXPECT_NE(diags.items()[0].message.find("cycle"), std::string::npos);
  EXPECT_EQ(source.text, std::string(kEnable) + "#include \"a.glsl\"\n");  // unchanged

  for (int i = 0; i < 40; ++i)
    write("d" + std::to_string(i) + ".glsl", "#include \"d" + std::to_string(i + 1) + ".glsl\"\n");
  write("d40.glsl", "\n");
  SourceFile deep(top, std::string(kEnable) + "#include \"d0.glsl\"\n", Stage::Fragment);
  Diagnostics deep_diags;
  EXPECT_FALSE(preprocess(deep, {}, deep_diags));
  ASSERT_EQ(deep_diags.items().size(), 1u);
  EXPECT_NE(deep_diags.items()[0].message.find("deeper than 32"), std::string::npos);
}

TEST_F(Preprocess, IncludeNeedsTheExtension) {
  write("a.glsl", "\n");
  SourceFile source((dir_ / "top.frag").string(), "#include \"a.glsl\"\n", Stage::Fragment);
  Diagnostics diags;
  EXPECT_FALSE(preprocess(source, {}, diags));
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_NE(diags.items()[0].message.find("GL_GOOGLE_include_directive"), std::string::npos);
}

TEST_F(Preprocess, IncludesInCommentsAreNotRead) {
  SourceFile source("top.frag",
                    std::string(kEnable) + "/*\n#include \"none.glsl\"\n*/\n// #include \"x\"\n",
                    Stage::Fragment);
  Diagnostics diags;
  EXPECT_TRUE(preprocess(source, {}, diags));
}

TEST(Macros, DefinesAndUndefinesFollowVersion) {
  SourceFile source("s.frag", "// header\n#version 100\nvoid main() {}\n", Stage::Fragment);
  PreprocessOptions options;
  options.macros.push_back(*parse_define("A=2.0"));
  options.macros.push_back(*parse_define("B"));
  options.macros.push_back({false, "C", ""});
  Diagnostics diags;
  ASSERT_TRUE(preprocess(source, options, diags));
  EXPECT_EQ(source.text,
            "// header\n#version 100\n#define A 2.0\n#define B 1\n#undef C\nvoid main() {}\n");
  Diagnostics found;
  found.error("s.frag", 6, 1, "r", "main");
  found.error("s.frag", 3, 9, "r", "in -D");
  map_to_origin(source, found);
  EXPECT_EQ(found.items()[0].line, 3);
  EXPECT_EQ(found.items()[1].file, "<command line>");
  EXPECT_EQ(found.items()[1].line, 0);
}

TEST(Macros, DefineOptionsAreIdentifiers) {
  EXPECT_TRUE(parse_define("GL_X=1"));
  EXPECT_EQ(parse_define("N")->value, "1");
  EXPECT_EQ(parse_define("N=")->value, "");
  EXPECT_FALSE(parse_define("1N"));
  EXPECT_FALSE(parse_define("=1"));
  EXPECT_FALSE(parse_define("A-B"));
  EXPECT_FALSE(parse_define("A=1\n#define B"));
}

}  // namespace
}  // namespace shadecheck::validator
