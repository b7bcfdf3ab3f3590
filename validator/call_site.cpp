#include "validator/call_site.h"

#include <algorithm>

namespace shadecheck::validator {

std::optional<CallSpan> call_span(const std::vector<Token>& tokens, int line, int column) {
  const auto close = std::find_if(tokens.begin(), tokens.end(), [&](const Token& t) {
    return t.line == line && t.column == column;
  });
  if (close == tokens.end() || close->text != ")") return std::nullopt;
  int depth = 0;
  for (auto it = close; it != tokens.begin();) {
    --it;
    if (it->kind == Token::Kind::Comment) continue;
    if (it->text == ")") ++depth;
    if (it->text != "(") continue;
    if (depth-- > 0) continue;
    // The matching '(': the name is the token before it, comments aside.
    auto name = it;
    while (name != tokens.begin()) {
      --name;
      if (name->kind != Token::Kind::Comment) break;
    }
    if (name == it || name->kind != Token::Kind::Identifier) return std::nullopt;
    return CallSpan{name->line, name->column, close->line, close->column + 1};
  }
  return std::nullopt;
}

}  // namespace shadecheck::validator
