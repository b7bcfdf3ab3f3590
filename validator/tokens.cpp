#include "validator/tokens.h"

#include <array>
#include <cstring>

namespace shadecheck::validator {

namespace {

// Plain range checks, as the language's character set is ASCII: <cctype>'s classes cost a call
// into the C library for every character.
bool is_digit(unsigned char c) { return c >= '0' && c <= '9'; }
bool is_alpha(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_hex_digit(unsigned char c) {
  return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
bool is_ident_start(unsigned char c) { return is_alpha(c) || c == '_'; }
bool is_ident_char(unsigned char c) { return is_ident_start(c) || is_digit(c); }

}  // namespace

bool in_source_character_set(unsigned char c) {
  if (is_ident_char(c)) return true;
  if (c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r' || c == '\n') return true;
  return std::strchr(".+-/*%<>[](){}^|&~=!:;,?#", c) != nullptr && c != '\0';
}

namespace {

// Longest first, so that "<<=" wins over "<<" and "<".
constexpr std::array<std::string_view, 25> kMultiPunct = {
    "<<=", ">>=", "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "^^",
    "+=",  "-=",  "*=", "/=", "%=", "&=", "|=", "^=", "##", "->", "::", "..",
};

class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    // A token takes four bytes or more in most shaders, so most files need one allocation.
    tokens.reserve(text_.size() / 4 + 16);
    bool line_has_token = false;
    bool in_directive = false;
    while (pos_ < text_.size()) {
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (c == '\n') {
        advance(1);
        line_has_token = false;
        in_directive = false;
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f') {
        advance(1);
        continue;
      }
      Token t;
      t.offset = pos_;
      t.line = line_;
      t.column = column_;
      std::size_t len = 1;
      if (c == '/' && peek(1) == '/') {
        t.kind = Token::Kind::Comment;
        len = 2;
        // A backslash ending the line continues the comment onto the next (as GLSL ES 3.00's
        // line continuation does, and as browsers take it in WebGL 1 shaders too).
        while (pos_ + len < text_.size() && (text_[pos_ + len] != '\n' || continued(pos_ + len)))
          ++len;
      } else if (c == '/' && peek(1) == '*') {
        t.kind = Token::Kind::Comment;
        const auto end = text_.find("*/", pos_ + 2);
        len = (end == std::string_view::npos ? text_.size() : end + 2) - pos_;
      } else if (c == '#' && !line_has_token) {
        t.kind = Token::Kind::Hash;
        in_directive = true;
      } else if (is_ident_start(c)) {
        t.kind = Token::Kind::Identifier;
        while (pos_ + len < text_.size() &&
               is_ident_char(static_cast<unsigned char>(text_[pos_ + len])))
          ++len;
      } else if (is_digit(c) || (c == '.' && is_digit(static_cast<unsigned char>(peek(1))))) {
        t.kind = Token::Kind::Number;
        len = number_length();
      } else if (in_source_character_set(c)) {
        t.kind = Token::Kind::Punct;
        for (auto p : kMultiPunct) {
          if (p[0] == c && text_.substr(pos_, p.size()) == p) {
            len = p.size();
            break;
          }
        }
      } else {
        t.kind = Token::Kind::Invalid;
        // Keep a whole UTF-8 sequence together so the message can quote it.
        while (pos_ + len < text_.size() &&
               (static_cast<unsigned char>(text_[pos_ + len]) & 0xC0) == 0x80)
          ++len;
      }
      t.text = text_.substr(pos_, len);
      t.in_directive = in_directive;
      if (t.kind != Token::Kind::Comment) line_has_token = true;
      tokens.push_back(t);
      advance(len);
    }
    return tokens;
  }

 private:
  // Whether the new-line at `at` follows a backslash (with a carriage return between them).
  bool continued(std::size_t at) const {
    std::size_t before = at;
    if (before > 0 && text_[before - 1] == '\r') --before;
    return before > 0 && text_[before - 1] == '\\';
  }

  char peek(std::size_t ahead) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }

  std::size_t number_length() const {
    std::size_t len = 0;
    auto at = [&](std::size_t i) { return static_cast<unsigned char>(peek(i)); };
    if (at(0) == '0' && (at(1) == 'x' || at(1) == 'X')) {
      len = 2;
      while (is_hex_digit(at(len))) ++len;
      return len;
    }
    while (is_digit(at(len)) || at(len) == '.') ++len;
    if (at(len) == 'e' || at(len) == 'E') {
      std::size_t e = len + 1;
      if (at(e) == '+' || at(e) == '-') ++e;
      if (is_digit(at(e))) {
        len = e;
        while (is_digit(at(len))) ++len;
      }
    }
    return len;
  }

  void advance(std::size_t n) {
    for (std::size_t i = 0; i < n && pos_ < text_.size(); ++i, ++pos_) {
      if (text_[pos_] == '\n') {
        ++line_;
        column_ = 1;
      } else {
        ++column_;
      }
    }
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

std::vector<Token> tokenize(std::string_view text) { return Scanner(text).run(); }

}  // namespace shadecheck::validator
