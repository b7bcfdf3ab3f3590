// Adapting glslang's info log ("ERROR: file:3: 'tok' : message") into Diagnostics, once.
#pragma once

#include <string_view>
#include <vector>

#include "report/diagnostic.h"
#include "validator/source.h"
#include "validator/tokens.h"

namespace shadecheck::validator {

// glslang 12 prints no column: the column is where the quoted token first appears on the line.
// `tokens` are tokenize(source.text), for a caller that has them already.
void adapt_glslang_log(std::string_view log, const SourceFile& source, Diagnostics& diags);
void adapt_glslang_log(std::string_view log, const SourceFile& source,
                       const std::vector<Token>& tokens, Diagnostics& diags);

// The stable rule id for one of glslang's messages.
std::string_view rule_for_glslang_message(std::string_view message);

}  // namespace shadecheck::validator
