// GLSL ES 1.00 scoping rules glslang does not check, read off the source's tokens.
#pragma once

#include <vector>

#include "report/diagnostic.h"
#include "validator/source.h"
#include "validator/tokens.h"

namespace shadecheck::validator {

// GLSL ES 1.00 section 4.2.2: a function's parameters and the top level of its body are one
// scope, so a declaration there may not take a parameter's name (rule webgl-parameter-scope).
void check_parameter_scope(const SourceFile& source, const std::vector<Token>& tokens,
                           Diagnostics& diags);

}  // namespace shadecheck::validator
