// Where a call stands in the source. glslang places a built-in call at its closing parenthesis;
// a diagnostic about the call points at the function's name and spans to the parenthesis.
#pragma once

#include <optional>
#include <vector>

#include "validator/tokens.h"

namespace shadecheck::validator {

struct CallSpan {
  int line = 0, column = 0;          // the function's name
  int end_line = 0, end_column = 0;  // just after the closing parenthesis
};

// The call whose closing parenthesis is the token at `line`:`column`; nullopt when no ')' stands
// there or no name before its matching '('.
std::optional<CallSpan> call_span(const std::vector<Token>& tokens, int line, int column);

}  // namespace shadecheck::validator
