// A GLSL ES 1.00 tokenizer for the rules glslang does not check and for lifting source text.
// It keeps every character's position, so rules can point at a line and column and the lift can
// rewrite tokens in place without moving lines.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadecheck::validator {

struct Token {
  enum class Kind { Identifier, Number, Punct, Hash, Comment, Invalid };
  Kind kind = Kind::Punct;
  std::string_view text;
  std::size_t offset = 0;
  int line = 1;               // 1-based
  int column = 1;             // 1-based, in bytes
  bool in_directive = false;  // part of a preprocessor line (#define, #version, ...)
};

// Tokenizes the whole text. Comments are kept as tokens (rules look at them for suppressions);
// whitespace and line continuations are not tokens.
std::vector<Token> tokenize(std::string_view text);

// The GLSL ES 1.00 source character set (section 3.1), outside comments.
bool in_source_character_set(unsigned char c);

}  // namespace shadecheck::validator
