#include "validator/webgl_scope_rules.h"

#include <algorithm>
#include <array>
#include <set>
#include <string>

#include <fmt/format.h>

namespace shadecheck::validator {

namespace {

// Words that begin a statement other than a declaration, or qualify the type of one.
constexpr std::array<std::string_view, 12> kStatementWords = {
    "return", "if",       "else",    "for",    "while",     "do",
    "break",  "continue", "discard", "struct", "precision", "invariant"};
constexpr std::array<std::string_view, 4> kQualifiers = {"const", "highp", "mediump", "lowp"};

bool is_one_of(std::string_view word, const auto& list) {
  return std::find(list.begin(), list.end(), word) != list.end();
}

// The code's tokens: no comments, nothing of a directive.
std::vector<const Token*> code_tokens(const std::vector<Token>& tokens) {
  std::vector<const Token*> code;
  for (const Token& t : tokens) {
    if (!t.in_directive && t.kind != Token::Kind::Comment && t.kind != Token::Kind::Hash)
      code.push_back(&t);
  }
  return code;
}

// The parameter names of the list between code[open] '(' and its ')': each parameter's name is
// the identifier before the ',' or ')' (or before its array size) that ends it.
std::set<std::string_view> parameter_names(const std::vector<const Token*>& code, std::size_t open,
                                           std::size_t close) {
  std::set<std::string_view> names;
  for (std::size_t i = open + 1; i + 1 <= close; ++i) {
    const Token& t = *code[i];
    const std::string_view next = code[i + 1]->text;
    if (t.kind == Token::Kind::Identifier && i > open + 1 &&
        code[i - 1]->kind == Token::Kind::Identifier && (next == "," || next == ")" || next == "["))
      names.insert(t.text);
  }
  return names;
}

// Reports the declarations at the top level of the body code[open] '{' .. '}' that name one of
// the parameters; returns the index of the closing '}'.
std::size_t check_body(const SourceFile& source, const std::vector<const Token*>& code,
                       std::size_t open, std::string_view function,
                       const std::set<std::string_view>& parameters, Diagnostics& diags) {
  int depth = 0;
  for (std::size_t i = open; i < code.size(); ++i) {
    const std::string_view text = code[i]->text;
    if (text == "{") ++depth;
    if (text == "}" && --depth == 0) return i;
    if (depth != 1 || text == "{" || text == "}") continue;
    const std::string_view before = code[i - 1]->text;
    if (before != "{" && before != ";" && before != "}") continue;  // not a statement's start
    std::size_t j = i;
    while (j < code.size() && is_one_of(code[j]->text, kQualifiers)) ++j;
    if (j + 1 >= code.size() || code[j]->kind != Token::Kind::Identifier ||
        code[j + 1]->kind != Token::Kind::Identifier || is_one_of(code[j]->text, kStatementWords))
      continue;
    // A declaration: TYPE name [= init] [, name [= init]]... ;
    int nesting = 0;
    bool expect_name = true;
    for (std::size_t k = j + 1; k < code.size() && !(nesting == 0 && code[k]->text == ";"); ++k) {
      const Token& t = *code[k];
      if (t.text == "(" || t.text == "[") ++nesting;
      if (t.text == ")" || t.text == "]") --nesting;
      if (nesting == 0 && t.text == ",") expect_name = true;
      if (!expect_name || t.kind != Token::Kind::Identifier) continue;
      expect_name = false;
      if (parameters.count(t.text)) {
        diags.error(source.path, t.line, t.column, "webgl-parameter-scope",
                    fmt::format("'{}' is already a parameter of '{}': a function's parameters and "
                                "the top level of its body are one scope (GLSL ES 1.00 section "
                                "4.2.2)",
                                t.text, function));
      }
    }
  }
  return code.size();
}

}  // namespace

void check_parameter_scope(const SourceFile& source, const std::vector<Token>& tokens,
                           Diagnostics& diags) {
  const std::vector<const Token*> code = code_tokens(tokens);
  int depth = 0;
  for (std::size_t i = 0; i + 1 < code.size(); ++i) {
    const std::string_view text = code[i]->text;
    if (text == "{") ++depth;
    if (text == "}") depth = std::max(0, depth - 1);
    if (depth != 0 || code[i]->kind != Token::Kind::Identifier || code[i + 1]->text != "(")
      continue;
    // name ( ... ) { : a function definition at global scope.
    std::size_t close = i + 1;
    int parens = 0;
    for (; close < code.size(); ++close) {
      if (code[close]->text == "(") ++parens;
      if (code[close]->text == ")" && --parens == 0) break;
    }
    if (close + 1 >= code.size() || code[close + 1]->text != "{") continue;
    const auto parameters = parameter_names(code, i + 1, close);
    i = check_body(source, code, close + 1, code[i]->text, parameters, diags);
  }
}

}  // namespace shadecheck::validator
