// validator/source: a shader that is not well-formed UTF-8 (Unicode Table 3-7) is refused with the
// line and column of its first bad byte.
#include <string>

#include <gtest/gtest.h>

#include "validator/source.h"

namespace shadecheck::test {
namespace {

using validator::check_source_text;

// The one diagnostic check_source_text gave, as "line:column message [rule]".
std::string refusal(const std::string& text) {
  Diagnostics diags;
  const bool ok = check_source_text("s.frag", text, diags);
  if (ok) return diags.empty() ? "accepted" : "accepted with diagnostics";
  if (diags.items().size() != 1) return "several diagnostics";
  const Diagnostic& d = diags.items()[0];
  return std::to_string(d.line) + ":" + std::to_string(d.column) + " " + d.message + " [" + d.rule + "]";
}

const std::string kPrefix = "precision mediump float;\nvoid main() {\n  // ";
const std::string kSuffix = "\n}\n";
std::string shader_with(const std::string& bytes) { return kPrefix + bytes + kSuffix; }
const std::string kBadAt3x6 = "3:6 file is not valid UTF-8 [input]";

TEST(SourceUtf8, WellFormedSequencesAreAccepted) {
  for (const std::string s : {"caf\xC3\xA9", "\xE2\x82\xAC", "\xED\x9F\xBF", "\xEF\xBF\xBF", "\xF0\x90\x80\x80",
                              "\xF0\x9F\x98\x80", "\xF4\x8F\xBF\xBF"}) {
    EXPECT_EQ(refusal(shader_with(s)), "accepted") << testing::PrintToString(s);
  }
}

TEST(SourceUtf8, OverlongFormsAreRefused) {
  for (const std::string s : {"\xC0\xAF", "\xC1\xBF", "\xE0\x80\xAF", "\xE0\x9F\xBF", "\xF0\x80\x80\xAF",
                              "\xF0\x8F\xBF\xBF", "\xF0\x89\x90\x96"}) {
    EXPECT_EQ(refusal(shader_with(s)), kBadAt3x6) << testing::PrintToString(s);
  }
}

TEST(SourceUtf8, SurrogatesAreRefused) {
  for (const std::string s : {"\xED\xA0\x80", "\xED\xAD\xBF", "\xED\xB0\x80", "\xED\xBF\xBF"}) {
    EXPECT_EQ(refusal(shader_with(s)), kBadAt3x6) << testing::PrintToString(s);
  }
}

TEST(SourceUtf8, CodePointsAboveU10FFFFAreRefused) {
  for (const std::string s : {"\xF4\x90\x80\x80", "\xF4\xBF\xBF\xBF", "\xF5\x80\x80\x80", "\xF7\xBF\xBF\xBF",
                              "\xF8\x88\x80\x80\x80", "\xFE", "\xFF"}) {
    EXPECT_EQ(refusal(shader_with(s)), kBadAt3x6) << testing::PrintToString(s);
  }
}

TEST(SourceUtf8, TruncatedSequencesAreRefused) {
  for (const std::string s : {"\xC3", "\xE2\x82", "\xF0\x9F\x98"}) {
    EXPECT_EQ(refusal(shader_with(s)), kBadAt3x6) << testing::PrintToString(s);
  }
  // Cut off by the end of the file.
  EXPECT_EQ(refusal("void main() {}\n\xF0\x9F\x98"), "2:1 file is not valid UTF-8 [input]");
}

TEST(SourceUtf8, StrayContinuationBytesAreRefused) {
  EXPECT_EQ(refusal(shader_with("\x80")), kBadAt3x6);
  EXPECT_EQ(refusal(shader_with("\xBF")), kBadAt3x6);
  // After a whole sequence, one more continuation byte: the column is that byte's.
  EXPECT_EQ(refusal(shader_with("\xC3\xA9\xA9")), "3:8 file is not valid UTF-8 [input]");
}

TEST(SourceUtf8, TheFirstBadByteIsReported) {
  EXPECT_EQ(refusal("\xF0\x89\x90\x96 void main() {}\n"), "1:1 file is not valid UTF-8 [input]");
  EXPECT_EQ(refusal("void main() {\n  float x\xE2\x82\xAC = 1.0; \xFF \xC0\n}\n"),
            "2:21 file is not valid UTF-8 [input]");
}

}  // namespace
}  // namespace shadecheck::test
