#include "validator/glslang_messages.h"

#include <array>
#include <cctype>
#include <charconv>
#include <string>
#include <utility>

#include "report/utf8.h"
#include "validator/tokens.h"

namespace shadecheck::validator {

std::string_view rule_for_glslang_message(std::string_view message) {
  // The first match wins; the texts are glslang 12's.
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 9> kRules = {{
      {"loops not available", "appendix-a-loop"},
      {"inductive", "appendix-a-loop"},
      {"Non-constant-index-expression", "appendix-a-index"},
      {"index expression must be constant", "appendix-a-index"},
      {"required extension not requested", "webgl-extension-gated"},
      {"not supported for this version or the enabled extensions", "webgl-extension-gated"},
      {"requires declaration of default precision qualifier", "glsl-precision"},
      {"are reserved", "glsl-reserved-name"},
      {"Recursion detected", "webgl-recursion"},
  }};
  for (const auto& [needle, rule] : kRules) {
    if (message.find(needle) != std::string_view::npos) return rule;
  }
  return "glsl-compile";
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.remove_suffix(1);
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  return s;
}

// The token a message quotes, on the line it gives: the first of that spelling there, else the
// line's first token (a column where glslang gives none); null when the line has no token.
const Token* token_on_line(const std::vector<Token>& tokens, int line, std::string_view tok) {
  if (tok.empty()) return nullptr;
  for (const Token& t : tokens) {
    if (t.line == line && t.kind != Token::Kind::Comment && t.text == tok) return &t;
  }
  for (const Token& t : tokens) {
    if (t.line == line && t.kind != Token::Kind::Comment) return &t;  // the line's start
  }
  return nullptr;
}

// Whether a syntax error says a ';' was wanted where the token stands: glslang reports the
// token after a statement that lacks its ';' ("expecting COMMA or SEMICOLON").
bool wants_semicolon(std::string_view message) {
  const auto expecting = message.find("expecting");
  return message.find("syntax error") != std::string_view::npos &&
         expecting != std::string_view::npos &&
         message.find("SEMICOLON", expecting) != std::string_view::npos;
}

// Whether `t` can be the token glslang's parser names in "unexpected NAME" (its grammar's token
// names: RIGHT_BRACE, IDENTIFIER, FLOATCONSTANT, a keyword such as VEC4); any token when the
// message names none.
bool is_unexpected(const Token& t, std::string_view message) {
  const auto at = message.find("unexpected ");
  if (at == std::string_view::npos) return true;
  std::string_view name = message.substr(at + 11);
  name = name.substr(0, name.find_first_of(", "));
  if (name == "RIGHT_BRACE") return t.text == "}";
  if (name == "IDENTIFIER" || name == "TYPE_NAME") return t.kind == Token::Kind::Identifier;
  if (name.ends_with("CONSTANT")) return t.kind == Token::Kind::Number || name == "BOOLCONSTANT";
  if (t.text.size() != name.size()) return false;
  for (std::size_t i = 0; i < name.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(t.text[i])) != name[i]) return false;
  return true;
}

// Where a ';' is missing on `line`: the first token there that begins an operand, or closes the
// block, right after a token that ends one (`vec4(1.0)` then `gl_FragColor`, or then `}`), with
// nothing between them, and that is the token glslang's `message` says it did not expect: on
// `precision mediump float; void main() { ... vec4(1.0) }` the pair is `)` `}`, not `precision`
// `mediump`. The pair may straddle the line's start. Null when the line holds no such pair.
std::pair<const Token*, const Token*> missing_semicolon(const std::vector<Token>& tokens, int line,
                                                        std::string_view message) {
  auto ends_operand = [](const Token& t) {
    return t.kind == Token::Kind::Identifier || t.kind == Token::Kind::Number || t.text == ")" ||
           t.text == "]";
  };
  auto begins_operand = [](const Token& t) {
    return t.kind == Token::Kind::Identifier || t.kind == Token::Kind::Number;
  };
  const Token* previous = nullptr;
  for (const Token& t : tokens) {
    if (t.kind == Token::Kind::Comment || t.in_directive) continue;
    if (t.line == line && previous && ends_operand(*previous) &&
        (begins_operand(t) || t.text == "}") && is_unexpected(t, message))
      return {previous, &t};
    if (t.line > line) break;
    previous = &t;
  }
  return {nullptr, nullptr};
}

// Undo the "__" -> "Z_" spelling the front end used, for messages that quote identifiers.
std::string restore_underscores(std::string_view text, std::string_view original_line) {
  std::string out(text);
  for (auto p = out.find("Z_"); p != std::string::npos; p = out.find("Z_", p + 2)) {
    if (original_line.find("__") != std::string_view::npos) out[p] = '_';
  }
  return out;
}

// The text of 1-based line `line`, without its newline; empty past the end.
std::string_view line_of(std::string_view text, int line) {
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) {
    start = text.find('\n', start);
    if (start == std::string_view::npos) return {};
    ++start;
  }
  return text.substr(start, text.find('\n', start) - start);
}

}  // namespace

void adapt_glslang_log(std::string_view log, const SourceFile& source, Diagnostics& diags) {
  if (!log.empty()) adapt_glslang_log(log, source, tokenize(source.text), diags);
}

void adapt_glslang_log(std::string_view log, const SourceFile& source,
                       const std::vector<Token>& tokens, Diagnostics& diags) {
  std::size_t pos = 0;
  while (pos < log.size()) {
    auto end = log.find('\n', pos);
    if (end == std::string_view::npos) end = log.size();
    std::string_view entry = trim(log.substr(pos, end - pos));
    pos = end + 1;
    Severity severity;
    if (entry.starts_with("ERROR: "))
      severity = Severity::Error;
    else if (entry.starts_with("WARNING: "))
      severity = Severity::Warning;
    else
      continue;
    entry.remove_prefix(severity == Severity::Error ? 7 : 9);
    // Summary lines glslang appends: not diagnostics of their own.
    if (entry.find("compilation errors.  No code generated") != std::string_view::npos) continue;
    if (entry.find("compilation terminated") != std::string_view::npos) continue;
    int line = 0;
    const std::string prefix = source.path + ":";
    if (entry.starts_with(prefix)) {
      entry.remove_prefix(prefix.size());
      const auto colon = entry.find(':');
      const auto digits = entry.substr(0, colon);
      std::from_chars(digits.data(), digits.data() + digits.size(), line);
      entry = trim(colon == std::string_view::npos ? std::string_view{} : entry.substr(colon + 1));
    }
    // "'tok' : message"
    std::string_view tok;
    if (entry.starts_with("'")) {
      const auto close = entry.find("' :");
      if (close != std::string_view::npos) {
        tok = entry.substr(1, close - 1);
        entry = trim(entry.substr(close + 3));
      }
    }
    const std::string_view original = line >= 1 ? line_of(source.text, line) : std::string_view();
    std::string message = restore_underscores(entry, original);
    const std::string shown_tok = restore_underscores(tok, original);
    if (!shown_tok.empty() && shown_tok != "limitation" && shown_tok != "limitations") {
      message = "'" + shown_tok + "': " + message;
    }
    const std::string rule(rule_for_glslang_message(entry));
    const Token* at = token_on_line(tokens, line, shown_tok);
    // A statement without its ';' is reported at the token after it, often on the next line:
    // said instead at the end of the statement, where the ';' goes, as clang says it.
    if (wants_semicolon(entry)) {
      if (const auto [last, next] = missing_semicolon(tokens, line, entry); last) {
        const int after = last->column + static_cast<int>(last->text.size());
        diags.add({severity, source.path, last->line, after, rule,
                   escape_invalid_utf8("expected ';' at the end of this statement, before '" +
                                       std::string(next->text) + "'"),
                   last->line, after + 1});
        continue;
      }
    }
    // The range is the quoted token's where it was found.
    const bool quoted = at && at->text == shown_tok;
    diags.add({severity, source.path, line, at ? at->column : 0, rule,
               // glslang's scanner quotes a character outside the source character set one
               // byte at a time ("'\xd8' : unexpected token"), half of a UTF-8 sequence.
               escape_invalid_utf8(message), quoted ? line : 0,
               quoted ? at->column + static_cast<int>(at->text.size()) : 0});
  }
}

}  // namespace shadecheck::validator
