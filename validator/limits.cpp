#include "validator/limits.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "validator/tokens.h"

namespace shadecheck::validator {

namespace {

bool check_nesting(const SourceFile& source, const std::vector<Token>& tokens, Diagnostics& diags) {
  int depth = 0;
  for (const Token& t : tokens) {
    if (t.kind != Token::Kind::Punct) continue;
    if (t.text == "(" || t.text == "[" || t.text == "{") {
      if (++depth > kMaxNestingDepth) {
        diags.error(source.path, t.line, t.column, "limit",
                    fmt::format("brackets nest more than {} deep; shadecheck refuses such input",
                                kMaxNestingDepth));
        return false;
      }
    } else if ((t.text == ")" || t.text == "]" || t.text == "}") && depth > 0) {
      --depth;
    }
  }
  return true;
}

// An upper estimate of the token count after macro expansion, taken as the preprocessor would
// expand: definitions in order (#undef and redefinition included), a macro never expanding
// itself, a function-like macro's arguments expanded once and counted at every use of their
// parameter, so that doubling through arguments (#define A(x) x x, #define B1 A(B0), ...) grows
// the estimate as it grows the expansion. A pasted token (##) may name any macro, so it costs
// as much as the largest object-like one defined before it. Every cost stops growing just past
// the limit, so the estimate is cheap however large the expansion would be.
class MacroCost {
 public:
  struct Macro {
    bool function_like = false;
    std::vector<std::string> params;
    std::vector<Token> body;
  };

  // `pasting`: whether the shader pastes tokens anywhere, so that the largest object-like
  // macro's cost is needed.
  void define(const std::string& name, Macro macro, bool pasting) {
    const bool object_like = !macro.function_like;
    macros_[name] = std::move(macro);
    forget();
    if (pasting && object_like)
      largest_object_ = std::max(largest_object_, object_cost(name, macros_[name]));
  }
  void undefine(const std::string& name) {
    if (macros_.erase(name) > 0) forget();
  }

  // The cost of tokens[i] (an identifier outside a directive) and of the invocation it may
  // start; `i` is advanced past the invocation's closing parenthesis.
  double cost_at(const std::vector<Token>& tokens, std::size_t& i,
                 const std::map<std::string, double>& env) {
    const Token& t = tokens[i];
    if (t.kind != Token::Kind::Identifier) return 1.0;
    const std::string name(t.text);
    if (auto p = env.find(name); p != env.end()) return p->second;
    auto m = macros_.find(name);
    if (m == macros_.end() || expanding_.count(name) > 0) return 1.0;
    if (!m->second.function_like) return object_cost(name, m->second);
    std::size_t k = i + 1;
    while (k < tokens.size() && tokens[k].kind == Token::Kind::Comment) ++k;
    if (k >= tokens.size() || tokens[k].text != "(") return 1.0;
    std::vector<double> args(1, 0.0);
    int depth = 0;
    for (++k; k < tokens.size(); ++k) {
      const auto& a = tokens[k];
      if (a.kind == Token::Kind::Comment) continue;
      if (a.text == "(") ++depth;
      if (a.text == ")" && depth-- == 0) break;
      if (a.text == "," && depth == 0) {
        args.push_back(0.0);
        continue;
      }
      args.back() = capped(args.back() + cost_at(tokens, k, env));
    }
    i = std::min(k, tokens.size() - 1);
    return invoke(name, m->second, args);
  }

 private:
  static double capped(double v) { return std::min(v, 2.0 * kMaxMacroExpansion); }

  void forget() {
    object_memo_.clear();
    invoke_memo_.clear();
  }

  double object_cost(const std::string& name, const Macro& macro) {
    if (auto it = object_memo_.find(name); it != object_memo_.end()) return it->second;
    const double cost = body_cost(name, macro, {});
    return object_memo_[name] = cost;
  }

  double invoke(const std::string& name, const Macro& macro, const std::vector<double>& args) {
    std::map<std::string, double> env;
    for (std::size_t p = 0; p < macro.params.size(); ++p)
      env[macro.params[p]] = p < args.size() ? args[p] : 0.0;
    auto key = std::make_pair(name, args);
    if (auto it = invoke_memo_.find(key); it != invoke_memo_.end()) return it->second;
    const double cost = body_cost(name, macro, env);
    return invoke_memo_[std::move(key)] = cost;
  }

  double body_cost(const std::string& name, const Macro& macro,
                   const std::map<std::string, double>& env) {
    expanding_.insert(name);
    double total = 0.0;
    for (std::size_t i = 0; i < macro.body.size() && total <= kMaxMacroExpansion; ++i) {
      const Token& t = macro.body[i];
      const bool paste = t.text == "##" || (t.text == "#" && i + 1 < macro.body.size() &&
                                            macro.body[i + 1].text == "#" &&
                                            macro.body[i + 1].offset == t.offset + 1);
      if (paste) {
        total += largest_object_;
        if (t.text == "#") ++i;
      } else if (t.text == "#" && macro.function_like && i + 1 < macro.body.size()) {
        total += 1.0;  // a stringified parameter is one token
        ++i;
      } else {
        total += cost_at(macro.body, i, env);
      }
      total = capped(total);
    }
    expanding_.erase(name);
    return std::max(total, 0.0);
  }

  std::map<std::string, Macro> macros_;
  std::set<std::string> expanding_;
  std::map<std::string, double> object_memo_;
  std::map<std::pair<std::string, std::vector<double>>, double> invoke_memo_;
  double largest_object_ = 1.0;  // over the object-like macros defined so far
};

// The tokens of the directive line that starts at tokens[i] (the '#').
std::size_t directive_end(const std::vector<Token>& tokens, std::size_t i) {
  std::size_t k = i + 1;
  while (k < tokens.size() && tokens[k].in_directive && tokens[k].kind != Token::Kind::Hash) ++k;
  return k;
}

MacroCost::Macro read_definition(const std::vector<Token>& tokens, std::size_t name,
                                 std::size_t end) {
  MacroCost::Macro macro;
  std::size_t k = name + 1;
  // Function-like only when the parenthesis touches the name (C99 6.10.3, GLSL ES 3.4).
  if (k < end && tokens[k].text == "(" &&
      tokens[k].offset == tokens[name].offset + tokens[name].text.size()) {
    macro.function_like = true;
    for (++k; k < end && tokens[k].text != ")"; ++k) {
      if (tokens[k].kind == Token::Kind::Identifier) macro.params.emplace_back(tokens[k].text);
    }
    ++k;
  }
  for (; k < end; ++k) {
    if (tokens[k].kind != Token::Kind::Comment) macro.body.push_back(tokens[k]);
  }
  return macro;
}

bool refuse_expansion(const SourceFile& source, const Token& t, Diagnostics& diags) {
  diags.error(source.path, t.line, t.column, "limit",
              fmt::format("macro expansion would exceed {} tokens; shadecheck refuses such input",
                          static_cast<long long>(kMaxMacroExpansion)));
  return false;
}

bool check_macros(const SourceFile& source, const std::vector<Token>& tokens, Diagnostics& diags) {
  MacroCost cost;
  const bool pasting = source.text.find("##") != std::string::npos;
  std::size_t definitions = 0;
  double total = 0.0;
  double statement = 0.0;  // every token of the current statement, not only identifiers
  const std::map<std::string, double> no_parameters;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    if (t.kind == Token::Kind::Hash) {
      const std::size_t end = directive_end(tokens, i);
      const std::string_view directive = i + 1 < end ? tokens[i + 1].text : std::string_view();
      if (directive == "define" && i + 2 < end) {
        if (++definitions > kMaxMacroDefinitions) {
          diags.error(source.path, t.line, t.column, "limit",
                      fmt::format("more than {} macro definitions", kMaxMacroDefinitions));
          return false;
        }
        cost.define(std::string(tokens[i + 2].text), read_definition(tokens, i + 2, end), pasting);
      } else if (directive == "undef" && i + 2 < end) {
        cost.undefine(std::string(tokens[i + 2].text));
      } else if (directive == "if" || directive == "elif") {
        // The condition is macro-expanded before it is evaluated.
        for (std::size_t k = i + 2; k < end; ++k) {
          total += cost.cost_at(tokens, k, no_parameters);
          if (total > kMaxMacroExpansion)
            return refuse_expansion(source, tokens[std::min(k, end - 1)], diags);
        }
      }
      i = end - 1;
      continue;
    }
    if (t.in_directive || t.kind == Token::Kind::Comment) continue;
    std::size_t k = i;
    const double size = cost.cost_at(tokens, k, no_parameters);
    i = k;
    total += size;
    if (total > kMaxMacroExpansion) return refuse_expansion(source, t, diags);
    statement += size;
    if (statement > kMaxStatementTokens) {
      diags.error(
          source.path, t.line, t.column, "limit",
          fmt::format(
              "statement is longer than {} tokens (macros expanded); shadecheck refuses such input",
              static_cast<long long>(kMaxStatementTokens)));
      return false;
    }
    if (t.kind == Token::Kind::Punct && (t.text == ";" || t.text == "{" || t.text == "}"))
      statement = 0.0;
  }
  return true;
}

}  // namespace

bool check_input_limits(const SourceFile& source, Diagnostics& diags) {
  return check_input_limits(source, tokenize(source.text), diags);
}

bool check_input_limits(const SourceFile& source, const std::vector<Token>& tokens,
                        Diagnostics& diags) {
  return check_nesting(source, tokens, diags) && check_macros(source, tokens, diags);
}

}  // namespace shadecheck::validator
