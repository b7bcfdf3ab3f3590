// The source line and caret under a diagnostic in the text format.
#include <sstream>

#include <gtest/gtest.h>

#include "report/render.h"

namespace shadecheck {
namespace {

Diagnostic at(int line, int column) { return {Severity::Warning, "f", line, column, "r", "m"}; }

TEST(SourceExcerpt, CaretAndTildesUnderTheWordAtTheColumn) {
  const std::string text = "void main() {\n  float d = dot(a, b);\n}\n";
  EXPECT_EQ(source_excerpt(at(2, 13), text),
            " 2 |   float d = dot(a, b);\n"
            "   |             ^~~\n");
  EXPECT_EQ(source_excerpt(at(2, 0), text), " 2 |   float d = dot(a, b);\n");
}

TEST(SourceExcerpt, NothingForALineThatIsNotThere) {
  EXPECT_EQ(source_excerpt(at(0, 1), "x\n"), "");
  EXPECT_EQ(source_excerpt(at(5, 1), "x\n"), "");
  EXPECT_EQ(source_excerpt(at(1, 40), "x\n"), "");
}

TEST(SourceExcerpt, TabsAndUtf8KeepTheCaretUnderItsCharacter) {
  EXPECT_EQ(source_excerpt(at(1, 8), "\t// \xC3\xA9 x"), " 1 | \t// \xC3\xA9 x\n   | \t     ^\n");
}

TEST(SourceExcerpt, ALongLineIsCutAroundTheColumn) {
  const std::string line = std::string(300, 'a') + " bad " + std::string(300, 'b');
  const std::string excerpt = source_excerpt(at(1, 302), line);
  EXPECT_EQ(excerpt.find("bad"), 68u);  // " 1 | ..." then the 60 bytes before the column
  EXPECT_NE(excerpt.find("..."), std::string::npos);
  EXPECT_LT(excerpt.size(), 300u);
}

TEST(SourceExcerpt, RenderTextReadsTheNamedFileOnce) {
  int reads = 0;
  SourceTexts texts([&](const std::string& file) -> std::optional<std::string> {
    ++reads;
    if (file == "f") return std::string("one\ntwo\n");
    return std::nullopt;
  });
  Diagnostics diags;
  diags.add(at(2, 1));
  diags.add(at(1, 1));
  diags.add({Severity::Error, "missing", 1, 1, "r", "m"});
  std::ostringstream out;
  render_text(diags, out, texts);
  EXPECT_EQ(out.str(),
            "f:2:1: warning: m [r]\n 2 | two\n   | ^~~\n"
            "f:1:1: warning: m [r]\n 1 | one\n   | ^~~\n"
            "missing:1:1: error: m [r]\n");
  EXPECT_EQ(reads, 2);
}

}  // namespace
}  // namespace shadecheck
