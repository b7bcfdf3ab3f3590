// What the rules need to know about one parsed shader, read once from glslang's AST.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "validator/glslang_frontend.h"
#include "validator/interface.h"
#include "validator/tokens.h"

namespace shadecheck::validator {

struct FunctionFacts {
  std::string name;     // as written: "main", "shade"
  std::string mangled;  // glslang's signature, unique per overload
  int line = 0;
  int column = 0;
  std::set<std::string> callees;  // mangled
};

struct StructUse {
  std::string type_name;
  int depth = 0;
  int line = 0;
  int column = 0;
};

struct WriteSite {
  std::string name;
  int line = 0;
  int column = 0;
};

struct AstFacts {
  ShaderInterface interface;
  std::vector<FunctionFacts> functions;
  std::vector<StructUse> structs;              // every struct-typed variable the AST mentions
  std::vector<WriteSite> frag_outputs;         // writes to gl_FragColor / gl_FragData, in order
  std::vector<WriteSite> loop_index_out_args;  // loop index passed as out/inout (Appendix A 4)
  // Names an `invariant` declaration or statement makes invariant (varyings, gl_Position...),
  // each with where it is first named so.
  std::map<std::string, WriteSite> invariant;
  bool invariant_all = false;  // #pragma STDGL invariant(all): every output is invariant
  // A unary '+' before a struct-typed variable: glslang drops the '+' without a word, but only
  // field selection, equality and assignment apply to structures (GLSL ES 1.00 section 5.7).
  std::vector<WriteSite> unary_plus_structs;
  // What global initializers use that WebGL refuses there (validator/global_initializers.h).
  std::vector<WriteSite> global_initializer_faults;
  // Each uniform block's size in bytes laid out as std140, whatever its layout qualifier:
  // WebGL 2 lays every block out so (WebGL 2.0 "Only std140 layout supported in uniform blocks").
  std::map<std::string, int> std140_block_sizes;
  // Each struct-typed uniform's type spelled out with its members' precisions, types and names,
  // which the two stages' declarations must match (GLSL ES 1.00 section 4.3.4).
  std::map<std::string, std::string> uniform_structs;
};

// `tokens`: tokenize(source.text), where the declarations are found.
AstFacts collect_facts(const ParsedShader& shader, const SourceFile& source,
                       const std::vector<Token>& tokens);

// Location of a global's declaration: the first time the name appears as an identifier among
// the source's tokens (validator/tokens.h).
std::pair<int, int> declaration_site(const std::vector<Token>& tokens, const std::string& name);

}  // namespace shadecheck::validator
