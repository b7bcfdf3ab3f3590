// The mistakes the chapter teaches about, found by following values through glslang's AST.
#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include "validator/call_site.h"
#include "validator/rules.h"
#include "validator/tokens.h"

namespace shadecheck::validator {

namespace {

using glslang::TIntermTyped;

bool contains_word(std::string name, std::string_view word) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return name.find(word) != std::string::npos;
}

bool is_zero(const TIntermTyped* node) {
  const auto* c = node ? node->getAsConstantUnion() : nullptr;
  if (c == nullptr || c->getConstArray().size() < 1) return false;
  const auto& v = c->getConstArray()[0];
  return ((v.getType() == glslang::EbtFloat || v.getType() == glslang::EbtDouble) &&
          v.getDConst() == 0.0) ||
         (v.getType() == glslang::EbtInt && v.getIConst() == 0);
}

struct Site {
  int line = 0;
  int column = 0;
};

class LightingTraverser : public glslang::TIntermTraverser {
 public:
  explicit LightingTraverser(Stage stage) : stage_(stage) {}

  // Locals: the expression last assigned, so values can be followed through temporaries.
  std::map<long long, const TIntermTyped*> definitions;
  struct DotSite {
    Site at;
    std::optional<long long> stored_in;
  };
  std::vector<DotSite> unclamped_dots;
  std::set<long long> clamped_symbols;
  struct Unnormalised {
    Site at;
    std::string reason;
  };
  std::vector<Unnormalised> unnormalised;
  struct NormalTransform {
    Site at;
    std::string matrix;
  };
  std::vector<NormalTransform> normal_transforms;
  std::set<std::string> position_matrices;  // matrices that transform positions

  bool visitBinary(glslang::TVisit visit, glslang::TIntermBinary* node) override {
    if (visit == glslang::EvPreVisit && node->getOp() == glslang::EOpAssign) {
      if (const auto* symbol = node->getLeft()->getAsSymbolNode())
        definitions[symbol->getId()] = node->getRight();
    }
    // glslang builds dot() as a binary node or as an aggregate, depending on its operands.
    if (visit == glslang::EvPreVisit && node->getOp() == glslang::EOpDot)
      check_dot(node, node->getLeft(), node->getRight());
    if (visit == glslang::EvPreVisit && node->getOp() == glslang::EOpMatrixTimesVector) {
      if (const auto* matrix = node->getLeft()->getAsSymbolNode()) {
        const std::string name = matrix->getName().c_str();
        if (mentions(node->getRight(), "position")) position_matrices.insert(name);
        if (mentions_normal(node->getRight()) && !contains_word(name, "normal")) {
          normal_transforms.push_back({{node->getLoc().line, node->getLoc().column}, name});
        }
      }
    }
    return true;
  }

  bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) override {
    if (visit != glslang::EvPreVisit) return true;
    const auto& args = node->getSequence();
    if ((node->getOp() == glslang::EOpMax && args.size() == 2) ||
        (node->getOp() == glslang::EOpClamp && args.size() == 3)) {
      const auto* value = args[0]->getAsTyped();
      const auto* bound = args[1]->getAsTyped();
      if (node->getOp() == glslang::EOpMax && is_zero(value)) std::swap(value, bound);
      if (is_zero(bound)) {
        if (const auto* symbol = value->getAsSymbolNode()) clamped_symbols.insert(symbol->getId());
      }
    }
    if (node->getOp() == glslang::EOpDot && args.size() == 2) {
      check_dot(node, args[0]->getAsTyped(), args[1]->getAsTyped());
    }
    return true;
  }

 private:
  void check_dot(const TIntermTyped* dot, const TIntermTyped* a, const TIntermTyped* b) {
    if (!mentions_normal(a) && !mentions_normal(b)) return;  // not a lighting dot product
    for (const auto* operand : {a, b}) {
      if (!mentions_normal(operand)) continue;
      if (auto reason = unnormalised_reason(operand, 0)) {
        unnormalised.push_back({{operand->getLoc().line, operand->getLoc().column}, *reason});
      }
    }
    check_clamp(dot);
  }

  void check_clamp(const TIntermTyped* dot) {
    const Site at{dot->getLoc().line, dot->getLoc().column};
    auto* parent = getParentNode();
    if (auto* agg = parent ? parent->getAsAggregate() : nullptr) {
      const auto& args = agg->getSequence();
      if (agg->getOp() == glslang::EOpMax && args.size() == 2) {
        const auto* other = args[0] == dot ? args[1]->getAsTyped() : args[0]->getAsTyped();
        if (is_zero(other)) return;
      }
      if (agg->getOp() == glslang::EOpClamp && args.size() == 3 && args[0] == dot &&
          is_zero(args[1]->getAsTyped()))
        return;
    }
    if (auto* bin = parent ? parent->getAsBinaryNode() : nullptr) {
      if (bin->getOp() == glslang::EOpAssign && bin->getRight() == dot) {
        if (const auto* symbol = bin->getLeft()->getAsSymbolNode()) {
          unclamped_dots.push_back({at, symbol->getId()});
          return;
        }
      }
    }
    unclamped_dots.push_back({at, std::nullopt});
  }

  bool mentions(const TIntermTyped* node, std::string_view word, int hops = 0) const {
    if (node == nullptr || hops > 32) return false;
    if (const auto* symbol = node->getAsSymbolNode()) {
      if (!symbol->getType().isMatrix() && contains_word(symbol->getName().c_str(), word))
        return true;
      auto it = definitions.find(symbol->getId());
      return it != definitions.end() && mentions(it->second, word, hops + 1);
    }
    if (const auto* binary = node->getAsBinaryNode()) {
      return mentions(binary->getLeft(), word, hops + 1) ||
             mentions(binary->getRight(), word, hops + 1);
    }
    if (const auto* unary = node->getAsUnaryNode())
      return mentions(unary->getOperand(), word, hops + 1);
    if (const auto* agg = node->getAsAggregate()) {
      for (const auto* arg : agg->getSequence()) {
        if (mentions(arg->getAsTyped(), word, hops + 1)) return true;
      }
    }
    return false;
  }
  bool mentions_normal(const TIntermTyped* node) const { return mentions(node, "normal"); }

  // Why a normal reaching dot() may not have unit length, or nullopt when it does (or might).
  std::optional<std::string> unnormalised_reason(const TIntermTyped* node, int hops) const {
    if (node == nullptr || hops > 32) return std::nullopt;
    if (const auto* unary = node->getAsUnaryNode()) {
      if (unary->getOp() == glslang::EOpNormalize) return std::nullopt;
      return unnormalised_reason(unary->getOperand(), hops + 1);
    }
    if (const auto* symbol = node->getAsSymbolNode()) {
      const auto storage = symbol->getType().getQualifier().storage;
      if (stage_ == Stage::Fragment && storage == glslang::EvqVaryingIn) {
        return fmt::format("'{}' is interpolated, which shortens it: normalize it before lighting",
                           symbol->getName().c_str());
      }
      auto it = definitions.find(symbol->getId());
      return it == definitions.end() ? std::nullopt : unnormalised_reason(it->second, hops + 1);
    }
    if (const auto* binary = node->getAsBinaryNode()) {
      if (binary->getOp() == glslang::EOpMatrixTimesVector) {
        const auto* matrix = binary->getLeft()->getAsSymbolNode();
        return fmt::format(
            "the normal leaves '{}' unnormalised, and a matrix may scale it: normalize it "
            "before lighting",
            matrix ? matrix->getName().c_str() : "a matrix product");
      }
      if (binary->getOp() == glslang::EOpVectorSwizzle)
        return unnormalised_reason(binary->getLeft(), hops + 1);
      return std::nullopt;
    }
    if (const auto* agg = node->getAsAggregate()) {
      if (agg->isConstructor() && agg->getSequence().size() == 1) {
        return unnormalised_reason(agg->getSequence()[0]->getAsTyped(), hops + 1);
      }
    }
    return std::nullopt;
  }

  Stage stage_;
};

bool has_default_float_precision(const std::vector<Token>& tokens) {
  for (std::size_t i = 0; i + 2 < tokens.size(); ++i) {
    if (tokens[i].text == "precision" && tokens[i + 2].text == "float" && !tokens[i].in_directive)
      return true;
  }
  return false;
}

void check_unused(const SourceFile& source, const AstFacts& facts, Diagnostics& diags) {
  for (const auto& v : facts.interface.variables) {
    const std::string kind(to_string(v.storage));
    if (v.storage == Storage::Output) continue;  // an output is the shader's result, not an input
    if (v.storage == Storage::Varying && source.stage == Stage::Vertex) {
      if (!v.statically_written) {
        diags.warning(source.path, v.line, v.column, "unused-varying",
                      fmt::format("varying '{}' is declared but never written", v.name));
      }
    } else if (!v.statically_used) {
      diags.warning(source.path, v.line, v.column, "unused-" + kind,
                    fmt::format("{} '{}' is declared but never used", kind, v.name));
    }
  }
}

}  // namespace

void check_lighting_rules(const SourceFile& source, const std::vector<Token>& tokens,
                          const ParsedShader& shader, const AstFacts& facts, Diagnostics& diags) {
  if (source.stage == Stage::Fragment && !has_default_float_precision(tokens)) {
    diags.warning(source.path, 1, 1, "missing-default-precision",
                  fmt::format("fragment shader declares no default float precision; GLSL ES {} "
                              "gives fragment shaders none (add 'precision mediump float;')",
                              facts.interface.version == 300 ? "3.00" : "1.00"));
  }
  LightingTraverser traverser(source.stage);
  if (auto* root = shader.intermediate().getTreeRoot()) root->traverse(&traverser);
  for (const auto& dot : traverser.unclamped_dots) {
    if (dot.stored_in && traverser.clamped_symbols.count(*dot.stored_in)) continue;
    // At `dot` and over the call, not at the closing parenthesis glslang gives.
    const auto call = call_span(tokens, dot.at.line, dot.at.column);
    diags.add({Severity::Warning, source.path, call ? call->line : dot.at.line,
               call ? call->column : dot.at.column, "unclamped-dot",
               "dot product of the light direction and the normal is not clamped at 0: surfaces "
               "facing away from the light go negative (use max(dot(...), 0.0))",
               call ? call->end_line : 0, call ? call->end_column : 0});
  }
  for (const auto& u : traverser.unnormalised) {
    diags.warning(source.path, u.at.line, u.at.column, "unnormalized-normal",
                  "normal used in lighting without normalize: " + u.reason);
  }
  for (const auto& t : traverser.normal_transforms) {
    const bool transforms_positions = traverser.position_matrices.count(t.matrix) > 0;
    if (!transforms_positions && !contains_word(t.matrix, "model") &&
        !contains_word(t.matrix, "mvp"))
      continue;
    diags.warning(source.path, t.at.line, t.at.column, "normal-matrix",
                  fmt::format("normal transformed by '{}', which {}; use the normal matrix (the "
                              "inverse transpose of the model matrix)",
                              t.matrix,
                              transforms_positions ? "also transforms positions"
                                                   : "is a model or MVP matrix"));
  }
  check_unused(source, facts, diags);
}

}  // namespace shadecheck::validator
