#include "validator/conditionals.h"

#include <cctype>
#include <cstdlib>

namespace shadecheck::validator {

namespace {

bool word_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// The text of a directive without its comments: a // comment ends it, a /* */ comment is a
// space.
std::string without_comments(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.substr(i, 2) == "//") break;
    if (s.substr(i, 2) == "/*") {
      const auto end = s.find("*/", i + 2);
      if (end == std::string_view::npos) break;
      out += ' ';
      i = end + 1;
      continue;
    }
    out += s[i];
  }
  return out;
}

struct Token {
  enum Kind { Number, Name, Op } kind;
  std::string text;
  long long value = 0;
};

std::optional<std::vector<Token>> tokenize(std::string_view s) {
  std::vector<Token> tokens;
  static constexpr std::string_view kTwo[] = {"&&", "||", "==", "!=", "<=", ">=", "<<", ">>"};
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      ++i;
    } else if (word_start(c)) {
      std::size_t end = i;
      while (end < s.size() && word_char(s[end])) ++end;
      tokens.push_back({Token::Name, std::string(s.substr(i, end - i))});
      i = end;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t end = i;
      while (end < s.size() && word_char(s[end])) ++end;
      std::string digits(s.substr(i, end - i));
      while (!digits.empty() && (digits.back() == 'u' || digits.back() == 'U')) digits.pop_back();
      char* stop = nullptr;
      const long long value = std::strtoll(digits.c_str(), &stop, 0);
      if (digits.empty() || *stop != '\0') return std::nullopt;
      tokens.push_back({Token::Number, digits, value});
      i = end;
    } else {
      std::string op(1, c);
      for (const auto two : kTwo) {
        if (s.substr(i, 2) == two) op = std::string(two);
      }
      if (op.size() == 1 && std::string_view("()!~+-*/%<>&^|").find(c) == std::string_view::npos)
        return std::nullopt;
      tokens.push_back({Token::Op, op});
      i += op.size();
    }
  }
  return tokens;
}

// Precedence climbing over the macro-expanded tokens, as C's #if reads them.
class Evaluator {
 public:
  explicit Evaluator(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  std::optional<long long> run() {
    auto value = binary(0);
    if (!value || at_ != tokens_.size()) return std::nullopt;
    return value;
  }

 private:
  static int precedence(const std::string& op) {
    static const std::map<std::string, int, std::less<>> table = {
        {"||", 1}, {"&&", 2}, {"|", 3}, {"^", 4},  {"&", 5},  {"==", 6},
        {"!=", 6}, {"<", 7},  {">", 7}, {"<=", 7}, {">=", 7}, {"<<", 8},
        {">>", 8}, {"+", 9},  {"-", 9}, {"*", 10}, {"/", 10}, {"%", 10}};
    const auto it = table.find(op);
    return it == table.end() ? -1 : it->second;
  }

  std::optional<long long> unary() {
    if (at_ == tokens_.size()) return std::nullopt;
    const Token token = tokens_[at_++];
    if (token.kind == Token::Number) return token.value;
    if (token.kind == Token::Name) return std::nullopt;  // left by the expansion: not a value
    if (token.text == "(") {
      auto value = binary(0);
      if (!value || at_ == tokens_.size() || tokens_[at_].text != ")") return std::nullopt;
      ++at_;
      return value;
    }
    auto operand = unary();
    if (!operand) return std::nullopt;
    if (token.text == "!") return *operand == 0 ? 1 : 0;
    if (token.text == "~") return ~*operand;
    if (token.text == "-") return -*operand;
    if (token.text == "+") return *operand;
    return std::nullopt;
  }

  std::optional<long long> binary(int min_precedence) {
    auto left = unary();
    while (left && at_ < tokens_.size() && tokens_[at_].kind == Token::Op) {
      const std::string op = tokens_[at_].text;
      const int p = precedence(op);
      if (p < 0 || p < min_precedence) break;
      ++at_;
      auto right = binary(p + 1);
      if (!right) return std::nullopt;
      left = apply(op, *left, *right);
    }
    return left;
  }

  static std::optional<long long> apply(const std::string& op, long long a, long long b) {
    if ((op == "/" || op == "%") && b == 0) return std::nullopt;
    if ((op == "<<" || op == ">>") && (b < 0 || b > 62)) return std::nullopt;
    if (op == "||") return (a || b) ? 1 : 0;
    if (op == "&&") return (a && b) ? 1 : 0;
    if (op == "|") return a | b;
    if (op == "^") return a ^ b;
    if (op == "&") return a & b;
    if (op == "==") return a == b ? 1 : 0;
    if (op == "!=") return a != b ? 1 : 0;
    if (op == "<") return a < b ? 1 : 0;
    if (op == ">") return a > b ? 1 : 0;
    if (op == "<=") return a <= b ? 1 : 0;
    if (op == ">=") return a >= b ? 1 : 0;
    if (op == "<<") return a << b;
    if (op == ">>") return a >> b;
    if (op == "+") return a + b;
    if (op == "-") return a - b;
    if (op == "*") return a * b;
    if (op == "/") return a / b;
    return a % b;
  }

  std::vector<Token> tokens_;
  std::size_t at_ = 0;
};

}  // namespace

std::optional<MacroDefinition> parse_macro_definition(std::string_view rest) {
  const std::string text = without_comments(rest);
  std::string_view s = text;
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string_view::npos || !word_start(s[begin])) return std::nullopt;
  std::size_t end = begin;
  while (end < s.size() && word_char(s[end])) ++end;
  MacroDefinition macro;
  macro.name = std::string(s.substr(begin, end - begin));
  // Only a parenthesis right after the name makes a function-like macro.
  macro.function_like = end < s.size() && s[end] == '(';
  std::string_view body = s.substr(end);
  if (macro.function_like) {
    const auto close = body.find(')');
    body = close == std::string_view::npos ? std::string_view() : body.substr(close + 1);
  }
  macro.body = std::string(trim(body));
  return macro;
}

void ConditionalGroups::define(const std::string& name, std::string body, bool function_like) {
  macros_[name] = {std::move(body), function_like};
}

void ConditionalGroups::undefine(const std::string& name) { macros_.erase(name); }

bool ConditionalGroups::condition(std::string_view expression) const {
  return evaluate(expression).value_or(1) != 0;
}

void ConditionalGroups::directive(std::string_view name, std::string_view rest) {
  const bool outer = active();
  auto first_word = [&] {
    const std::string text = without_comments(rest);
    const std::string_view s = trim(text);
    std::size_t end = 0;
    while (end < s.size() && word_char(s[end])) ++end;
    return std::string(s.substr(0, end));
  };
  if (name == "if" || name == "ifdef" || name == "ifndef") {
    bool taken = false;
    if (outer) {
      if (name == "if")
        taken = condition(rest);
      else
        taken = defined(first_word()) == (name == "ifdef");
    }
    groups_.push_back({outer, taken, outer && taken});
  } else if (name == "elif" || name == "else") {
    if (groups_.empty()) return;  // unmatched: glslang reports it
    Group& group = groups_.back();
    const bool take = group.outer_active && !group.taken && (name == "else" || condition(rest));
    group.active = take;
    group.taken = group.taken || take;
  } else if (name == "endif") {
    if (!groups_.empty()) groups_.pop_back();
  } else if (outer && name == "define") {
    if (auto macro = parse_macro_definition(rest))
      define(macro->name, macro->body, macro->function_like);
  } else if (outer && name == "undef") {
    undefine(first_word());
  }
}

std::optional<long long> ConditionalGroups::evaluate(std::string_view expression) const {
  auto tokens = tokenize(without_comments(expression));
  if (!tokens) return std::nullopt;
  // `defined NAME` and `defined(NAME)` first, then object-like macros replaced by their bodies
  // until none is left (a macro is not replaced inside its own expansion), and any other name
  // as 0, as C and glslang outside the ES profiles read it.
  std::vector<Token> expanded;
  std::vector<std::pair<std::vector<Token>, std::set<std::string>>> pending;
  pending.push_back({std::move(*tokens), {}});
  int steps = 0;
  while (!pending.empty()) {
    if (++steps > 10000) return std::nullopt;
    auto& [list, hidden] = pending.back();
    if (list.empty()) {
      pending.pop_back();
      continue;
    }
    Token token = list.front();
    list.erase(list.begin());
    if (token.kind == Token::Name && token.text == "defined") {
      bool paren = !list.empty() && list.front().text == "(";
      if (paren) list.erase(list.begin());
      if (list.empty() || list.front().kind != Token::Name) return std::nullopt;
      const bool is = defined(list.front().text);
      list.erase(list.begin());
      if (paren) {
        if (list.empty() || list.front().text != ")") return std::nullopt;
        list.erase(list.begin());
      }
      expanded.push_back({Token::Number, is ? "1" : "0", is ? 1 : 0});
      continue;
    }
    if (token.kind != Token::Name) {
      expanded.push_back(token);
      continue;
    }
    const auto macro = macros_.find(token.text);
    if (macro == macros_.end() || hidden.contains(token.text)) {
      expanded.push_back({Token::Number, "0", 0});
      continue;
    }
    if (macro->second.function_like) return std::nullopt;
    auto body = tokenize(macro->second.body);
    if (!body) return std::nullopt;
    std::set<std::string> inner = hidden;
    inner.insert(token.text);
    pending.push_back({std::move(*body), std::move(inner)});
  }
  return Evaluator(std::move(expanded)).run();
}

}  // namespace shadecheck::validator
