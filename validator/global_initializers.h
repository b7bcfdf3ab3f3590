// What a global variable's initializer may not use under WebGL 1, found in glslang's AST.
// Private to validator/ (glslang's types show through).
#pragma once

#include <vector>

#include <glslang/MachineIndependent/localintermediate.h>

#include "validator/ast_facts.h"

namespace shadecheck::validator {

// The uses in global initializers that WebGL refuses: a global initializer runs before main(),
// so it may read constants, uniforms, other globals and built-in functions, but not
// attributes, varyings or the fragment built-ins, not call a texture lookup or a function of
// the shader, and not assign. Each is a WriteSite whose name says what was used.
std::vector<WriteSite> global_initializer_faults(TIntermNode* root);

}  // namespace shadecheck::validator
