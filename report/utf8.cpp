#include "report/utf8.h"

namespace shadecheck {

namespace {

bool in(unsigned char c, unsigned char low, unsigned char high) { return c >= low && c <= high; }

}  // namespace

std::size_t utf8_sequence_length(std::string_view text, std::size_t offset) {
  if (offset >= text.size()) return 0;
  const std::size_t left = text.size() - offset;
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[offset + k]); };
  const unsigned char first = byte(0);
  if (first < 0x80) return 1;
  // Table 3-7: the lead byte fixes the length and the range of the second byte; every later
  // byte is 80..BF.
  std::size_t length = 0;
  unsigned char second_low = 0x80, second_high = 0xBF;
  if (in(first, 0xC2, 0xDF))
    length = 2;
  else if (first == 0xE0)
    length = 3, second_low = 0xA0;
  else if (in(first, 0xE1, 0xEC) || in(first, 0xEE, 0xEF))
    length = 3;
  else if (first == 0xED)
    length = 3, second_high = 0x9F;
  else if (first == 0xF0)
    length = 4, second_low = 0x90;
  else if (in(first, 0xF1, 0xF3))
    length = 4;
  else if (first == 0xF4)
    length = 4, second_high = 0x8F;
  else
    return 0;  // 80..BF (a continuation byte), C0, C1, F5..FF
  if (left < length) return 0;
  if (!in(byte(1), second_low, second_high)) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (!in(byte(k), 0x80, 0xBF)) return 0;
  }
  return length;
}

std::size_t first_invalid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t length = utf8_sequence_length(text, i);
    if (length == 0) return i;
    i += length;
  }
  return std::string_view::npos;
}

std::string escape_invalid_utf8(std::string_view text) {
  const std::size_t bad = first_invalid_utf8(text);
  if (bad == std::string_view::npos) return std::string(text);
  constexpr std::string_view kHex = "0123456789ABCDEF";
  std::string out(text.substr(0, bad));
  std::size_t i = bad;
  while (i < text.size()) {
    const std::size_t length = utf8_sequence_length(text, i);
    if (length > 0) {
      out.append(text.substr(i, length));
      i += length;
      continue;
    }
    // One byte at a time, so that the bytes after a bad lead byte are judged on their own.
    const auto c = static_cast<unsigned char>(text[i]);
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 0xF];
    ++i;
  }
  return out;
}

}  // namespace shadecheck
