// UTF-8 as the Unicode standard defines it (Table 3-7, well-formed byte sequences), and the one
// escaping every renderer relies on: JSON, SARIF, Code Quality and JUnit XML are UTF-8 documents,
// so a string that is not valid UTF-8 would make them ill-formed (or make nlohmann::json throw).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace shadecheck {

// The length of the well-formed sequence that starts at text[offset], or 0 when the bytes there
// are not one: an overlong form (C0, C1, E0 80..9F, F0 80..8F), a surrogate (ED A0..BF), a code
// point above U+10FFFF (F4 90..BF, F5..FF), a stray continuation byte, or a truncated sequence.
std::size_t utf8_sequence_length(std::string_view text, std::size_t offset);

// The byte offset of the first byte that does not start a well-formed sequence, or npos.
std::size_t first_invalid_utf8(std::string_view text);
inline bool is_valid_utf8(std::string_view text) {
  return first_invalid_utf8(text) == std::string_view::npos;
}

// `text` with every byte that is not part of a well-formed sequence written as \xNN (upper-case
// hex, e.g. "\xF0"); valid text comes back unchanged.
std::string escape_invalid_utf8(std::string_view text);

}  // namespace shadecheck
