// report/utf8.h against the Unicode standard's Table 3-7 (well-formed UTF-8 byte sequences): each
// class of ill-formed input is refused at its first byte, and escaped byte by byte.
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "report/utf8.h"

namespace shadecheck::test {
namespace {

constexpr auto npos = std::string_view::npos;

TEST(Utf8, AcceptsEveryRowOfTable37AtItsBounds) {
  for (const std::string s :
       {"\x01\x7F", "\xC2\x80", "\xDF\xBF", "\xE0\xA0\x80", "\xE0\xBF\xBF", "\xE1\x80\x80",
        "\xEC\xBF\xBF", "\xED\x80\x80", "\xED\x9F\xBF", "\xEE\x80\x80", "\xEF\xBF\xBF",
        "\xF0\x90\x80\x80", "\xF0\xBF\xBF\xBF", "\xF1\x80\x80\x80", "\xF3\xBF\xBF\xBF",
        "\xF4\x80\x80\x80", "\xF4\x8F\xBF\xBF"}) {
    EXPECT_EQ(first_invalid_utf8(s), npos) << testing::PrintToString(s);
    EXPECT_EQ(escape_invalid_utf8(s), s);
  }
  EXPECT_EQ(first_invalid_utf8(std::string_view("\0", 1)), npos);
  EXPECT_EQ(first_invalid_utf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"), npos);
}

TEST(Utf8, RefusesOverlongForms) {
  EXPECT_EQ(first_invalid_utf8("a\xC0\x80"), 1u);
  EXPECT_EQ(first_invalid_utf8("a\xC1\xBF"), 1u);
  EXPECT_EQ(first_invalid_utf8("ab\xE0\x80\x80"), 2u);
  EXPECT_EQ(first_invalid_utf8("ab\xE0\x9F\xBF"), 2u);
  EXPECT_EQ(first_invalid_utf8("\xF0\x80\x80\x80"), 0u);
  EXPECT_EQ(first_invalid_utf8("\xF0\x8F\xBF\xBF"), 0u);
  // The input the fuzzer found: F0 89 is an overlong lead, not the start of U+49416.
  EXPECT_EQ(first_invalid_utf8("x = \xF0\x89\x90\x96;"), 4u);
}

TEST(Utf8, RefusesSurrogates) {
  EXPECT_EQ(first_invalid_utf8("\xED\xA0\x80"), 0u);              // U+D800
  EXPECT_EQ(first_invalid_utf8("ok\xED\xBF\xBF"), 2u);            // U+DFFF
  EXPECT_EQ(first_invalid_utf8("\xED\xA0\xBD\xED\xB8\x80"), 0u);  // a CESU-8 pair
}

TEST(Utf8, RefusesCodePointsAboveU10FFFF) {
  EXPECT_EQ(first_invalid_utf8("\xF4\x90\x80\x80"), 0u);
  EXPECT_EQ(first_invalid_utf8("\xF4\xBF\xBF\xBF"), 0u);
  for (int lead = 0xF5; lead <= 0xFF; ++lead) {
    const std::string s = std::string("z") + static_cast<char>(lead) + "\x80\x80\x80";
    EXPECT_EQ(first_invalid_utf8(s), 1u) << lead;
  }
}

TEST(Utf8, RefusesTruncatedSequences) {
  EXPECT_EQ(first_invalid_utf8("abc\xC3"), 3u);
  EXPECT_EQ(first_invalid_utf8("\xE2\x82"), 0u);
  EXPECT_EQ(first_invalid_utf8("\xF0\x9F\x98"), 0u);
  EXPECT_EQ(first_invalid_utf8("\xE2\x82x"), 0u);  // cut short by an ASCII byte
  EXPECT_EQ(first_invalid_utf8("\xF0\x9F\x98 "), 0u);
}

TEST(Utf8, RefusesStrayContinuationBytes) {
  EXPECT_EQ(first_invalid_utf8("\x80"), 0u);
  EXPECT_EQ(first_invalid_utf8("a\xBF"), 1u);
  EXPECT_EQ(first_invalid_utf8("\xC3\xA9\xA9"), 2u);  // one continuation too many
}

TEST(Utf8, EscapesEachBadByteAsUpperCaseHex) {
  EXPECT_EQ(escape_invalid_utf8("x = \xF0\x89\x90\x96;"), "x = \\xF0\\x89\\x90\\x96;");
  EXPECT_EQ(escape_invalid_utf8("caf\xE9"), "caf\\xE9");
  EXPECT_EQ(escape_invalid_utf8("\xED\xA0\x80!"), "\\xED\\xA0\\x80!");
  EXPECT_EQ(escape_invalid_utf8("\xC3"), "\\xC3");
  // The valid sequence after a bad byte is kept whole.
  EXPECT_EQ(escape_invalid_utf8("\xFF\xC3\xA9\xE2\x82"), "\\xFF\xC3\xA9\\xE2\\x82");
  EXPECT_TRUE(is_valid_utf8(escape_invalid_utf8("\xC0\xAF\xF5\xF4\x90\x80\x80")));
}

TEST(Utf8, SequenceLength) {
  EXPECT_EQ(utf8_sequence_length("a", 0), 1u);
  EXPECT_EQ(utf8_sequence_length("\xC3\xA9", 0), 2u);
  EXPECT_EQ(utf8_sequence_length("\xC3\xA9", 1), 0u);
  EXPECT_EQ(utf8_sequence_length("\xE2\x82\xAC", 0), 3u);
  EXPECT_EQ(utf8_sequence_length("\xF4\x8F\xBF\xBF", 0), 4u);
  EXPECT_EQ(utf8_sequence_length("a", 1), 0u);
}

}  // namespace
}  // namespace shadecheck::test
