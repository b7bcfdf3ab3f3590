#include "validator/global_initializers.h"

#include <string>

#include "validator/glslang_types.h"

namespace shadecheck::validator {

namespace {

// An assignment, or an increment or decrement, which writes its operand too.
bool assigns(glslang::TOperator op) {
  return is_assignment(op) || op == glslang::EOpPostIncrement || op == glslang::EOpPostDecrement ||
         op == glslang::EOpPreIncrement || op == glslang::EOpPreDecrement;
}

class InitializerChecker : public glslang::TIntermTraverser {
 public:
  explicit InitializerChecker(std::vector<WriteSite>& faults) : faults_(faults) {}

  void visitSymbol(glslang::TIntermSymbol* symbol) override {
    const std::string name = symbol->getName().c_str();
    switch (symbol->getQualifier().storage) {
      case glslang::EvqVaryingIn:
      case glslang::EvqVaryingOut:
        add("'" + name + "', an attribute or varying", symbol->getLoc());
        break;
      case glslang::EvqFragCoord:
      case glslang::EvqFace:
      case glslang::EvqPointCoord:
        add("'" + name + "', which has a value only while main() runs", symbol->getLoc());
        break;
      default:
        break;
    }
  }

  bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) override {
    if (visit != glslang::EvPreVisit) return true;
    if (node->getOp() == glslang::EOpFunctionCall) {
      const std::string name = node->getName().c_str();
      add("a call of the shader's function '" + name.substr(0, name.find('(')) + "'",
          node->getLoc());
    } else if (node->isTexture()) {
      add("a texture lookup", node->getLoc());
    }
    return true;
  }

  bool visitUnary(glslang::TVisit visit, glslang::TIntermUnary* node) override {
    if (visit == glslang::EvPreVisit && node->isTexture()) add("a texture lookup", node->getLoc());
    if (visit == glslang::EvPreVisit && assigns(node->getOp()))
      add("an assignment", node->getLoc());
    return true;
  }

  bool visitBinary(glslang::TVisit visit, glslang::TIntermBinary* node) override {
    if (visit == glslang::EvPreVisit && assigns(node->getOp()))
      add("an assignment", node->getLoc());
    return true;
  }

 private:
  void add(std::string what, const glslang::TSourceLoc& loc) {
    faults_.push_back({std::move(what), loc.line, loc.column});
  }
  std::vector<WriteSite>& faults_;
};

// A global declaration with an initializer is `global = initializer` at the top of the tree,
// alone or in a sequence (`float a = x, b = y;`): only the right-hand sides are initializers.
void check_declaration(TIntermNode* node, InitializerChecker& checker) {
  if (auto* aggregate = node->getAsAggregate()) {
    if (aggregate->getOp() == glslang::EOpSequence) {
      for (auto* child : aggregate->getSequence()) check_declaration(child, checker);
    }
    return;  // functions and the linker objects
  }
  if (auto* binary = node->getAsBinaryNode(); binary && binary->getOp() == glslang::EOpAssign) {
    binary->getRight()->traverse(&checker);
  }
}

}  // namespace

std::vector<WriteSite> global_initializer_faults(TIntermNode* root) {
  std::vector<WriteSite> faults;
  InitializerChecker checker(faults);
  auto* sequence = root == nullptr ? nullptr : root->getAsAggregate();
  if (sequence == nullptr) return faults;
  for (auto* child : sequence->getSequence()) check_declaration(child, checker);
  return faults;
}

}  // namespace shadecheck::validator
