// The checks glslang does not make, each a rule with a stable id (docs/rules.md lists them).
#pragma once

#include <vector>

#include "report/diagnostic.h"
#include "validator/ast_facts.h"
#include "validator/source.h"
#include "validator/target.h"

namespace shadecheck::validator {

// The rules that read the source text take its tokens, tokenize(source.text), which the linter
// makes once for all of them.

// WebGL 1.0 section 6 rules read off the source text: #version, reserved prefixes, token and
// macro-name length, the source character set, extension directives.
void check_webgl_source_rules(const SourceFile& source, const std::vector<Token>& tokens,
                              Diagnostics& diags);

// Rules read off the AST: recursion, struct nesting, gl_FragColor with gl_FragData, loop
// indices passed as out parameters, packing limits, attribute count.
void check_webgl_ast_rules(const SourceFile& source, const AstFacts& facts, Diagnostics& diags);

// The chapter's mistakes: default precision, unclamped dot, unnormalised normals, normals through
// the wrong matrix, unused interface variables.
void check_lighting_rules(const SourceFile& source, const std::vector<Token>& tokens,
                          const ParsedShader& shader, const AstFacts& facts, Diagnostics& diags);

// Program rules: varyings written with the same type, uniforms agreeing in type and precision,
// packing of the varyings both stages share.
void check_program_rules(const AstFacts& vertex, const AstFacts& fragment, Diagnostics& diags);

// Appendix A section 7: can these {rows, columns} entries be packed into a rows x 4 grid?
bool fits_packing(std::vector<std::pair<int, int>> entries, int max_rows);

}  // namespace shadecheck::validator
