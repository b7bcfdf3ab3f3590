// A function of the shader that overloads a built-in's name: GLSL ES 1.00 allows it
// (`bool equal(mat2 a, mat2 b)` beside the built-in equal(vec2, vec2)), GLSL ES 3.00 and 3.10
// refuse it ("function name is redeclaration of existing name"). Functions are not part of the
// interface, so the shader's own overloads get a fresh name, and so do the calls that glslang's
// ES 1.00 front end resolved to them; calls of the built-in keep its name.
#include <algorithm>
#include <set>

#include <glslang/MachineIndependent/localintermediate.h>

#include "validator/call_site.h"
#include "validator/linter.h"
#include "validator/port_rewrite.h"
#include "validator/tokens.h"

namespace shadecheck::validator::port_detail {

namespace {

// GLSL ES 1.00's built-in functions (section 8), and the ones GLSL ES 3.00 adds that the lift
// does not already rename.
const std::set<std::string_view>& builtin_functions() {
  static const std::set<std::string_view> names = {"radians",
                                                   "degrees",
                                                   "sin",
                                                   "cos",
                                                   "tan",
                                                   "asin",
                                                   "acos",
                                                   "atan",
                                                   "pow",
                                                   "exp",
                                                   "log",
                                                   "exp2",
                                                   "log2",
                                                   "sqrt",
                                                   "inversesqrt",
                                                   "abs",
                                                   "sign",
                                                   "floor",
                                                   "ceil",
                                                   "fract",
                                                   "mod",
                                                   "min",
                                                   "max",
                                                   "clamp",
                                                   "mix",
                                                   "step",
                                                   "smoothstep",
                                                   "length",
                                                   "distance",
                                                   "dot",
                                                   "cross",
                                                   "normalize",
                                                   "faceforward",
                                                   "reflect",
                                                   "refract",
                                                   "matrixCompMult",
                                                   "lessThan",
                                                   "lessThanEqual",
                                                   "greaterThan",
                                                   "greaterThanEqual",
                                                   "equal",
                                                   "notEqual",
                                                   "any",
                                                   "all",
                                                   "not",
                                                   "dFdx",
                                                   "dFdy",
                                                   "fwidth",
                                                   "unpackSnorm2x16",
                                                   "unpackUnorm2x16",
                                                   "floatBitsToUint",
                                                   "uintBitsToFloat"};
  return names;
}

// The locations of the calls of `mangled` functions.
class CallFinder : public glslang::TIntermTraverser {
 public:
  explicit CallFinder(const std::set<std::string>& mangled) : mangled_(mangled) {}
  bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) override {
    if (visit == glslang::EvPreVisit && node->getOp() == glslang::EOpFunctionCall &&
        mangled_.count(node->getName().c_str()))
      calls.emplace_back(node->getLoc().line, node->getLoc().column);
    return true;
  }
  std::vector<std::pair<int, int>> calls;

 private:
  const std::set<std::string>& mangled_;
};

}  // namespace

std::string rename_builtin_overloads(const std::string& text, const LintResult& lint,
                                     std::map<std::string, std::string>& renamed) {
  if (!lint.facts || !lint.shader) return text;
  std::set<std::string> mangled;
  std::set<std::string> names;
  for (const auto& f : lint.facts->functions) {
    if (builtin_functions().count(f.name)) mangled.insert(f.mangled), names.insert(f.name);
  }
  if (names.empty()) return text;
  CallFinder finder(mangled);
  if (auto* root = lint.shader->intermediate().getTreeRoot()) root->traverse(&finder);
  const auto tokens = tokenize(text);
  std::set<std::string_view> used;
  for (const Token& t : tokens) used.insert(t.text);
  std::map<std::string, std::string> fresh;  // built-in name -> the overloads' new name
  for (const auto& n : names) {
    std::string name = n + "_";
    while (used.count(name)) name += "_";
    fresh[n] = name;
    renamed[name] = n;
  }
  std::vector<std::size_t> sites;  // token indices to rename
  for (std::size_t i = 0; i + 1 < tokens.size(); ++i) {
    const Token& t = tokens[i];
    if (t.kind != Token::Kind::Identifier || t.in_directive || !fresh.count(std::string(t.text)) ||
        tokens[i + 1].text != "(")
      continue;
    // A declaration or definition: a type stands before the name.
    std::size_t p = i;
    while (p > 0 && tokens[p - 1].kind == Token::Kind::Comment) --p;
    if (p > 0 && tokens[p - 1].kind == Token::Kind::Identifier && tokens[p - 1].text != "return") {
      sites.push_back(i);
      continue;
    }
  }
  // The calls glslang resolved to the shader's overloads: it places a call at its name, or at
  // its closing parenthesis.
  for (const auto& [line, column] : finder.calls) {
    int name_line = line, name_column = column;
    if (auto span = call_span(tokens, line, column))
      name_line = span->line, name_column = span->column;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      if (tokens[i].line == name_line && tokens[i].column == name_column &&
          fresh.count(std::string(tokens[i].text)))
        sites.push_back(i);
    }
  }
  std::sort(sites.begin(), sites.end());
  sites.erase(std::unique(sites.begin(), sites.end()), sites.end());
  std::string out = text;
  for (auto it = sites.rbegin(); it != sites.rend(); ++it) {
    const Token& t = tokens[*it];
    out.replace(t.offset, t.text.size(), fresh[std::string(t.text)]);
  }
  return out;
}

}  // namespace shadecheck::validator::port_detail
