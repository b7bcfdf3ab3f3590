#include "validator/linter.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "validator/limits.h"
#include "validator/rules.h"
#include "validator/tokens.h"

namespace shadecheck::validator {

namespace {

struct Suppressions {
  std::set<std::string> file_wide;
  std::map<int, std::set<std::string>> by_line;
};

std::set<std::string> rule_list(std::string_view text) {
  std::set<std::string> rules;
  std::string word;
  std::istringstream in{std::string(text)};
  while (in >> word) {
    std::stringstream split(word);
    std::string part;
    while (std::getline(split, part, ',')) {
      if (!part.empty()) rules.insert(part);
    }
  }
  return rules;
}

Suppressions read_suppressions(const std::vector<Token>& tokens) {
  Suppressions s;
  for (const Token& t : tokens) {
    if (t.kind != Token::Kind::Comment) continue;
    std::string_view body = t.text.substr(2);
    while (!body.empty() && body.front() == ' ') body.remove_prefix(1);
    constexpr std::string_view kNextLine = "shadecheck-disable-next-line";
    constexpr std::string_view kFile = "shadecheck-disable";
    if (body.starts_with(kNextLine)) {
      s.by_line[t.line + 1].merge(rule_list(body.substr(kNextLine.size())));
    } else if (body.starts_with(kFile)) {
      s.file_wide.merge(rule_list(body.substr(kFile.size())));
    }
  }
  return s;
}

}  // namespace

void apply_suppressions(const SourceFile& source, const LintOptions& options, Diagnostics& diags) {
  apply_suppressions(source, tokenize(source.text), options, diags);
}

void apply_suppressions(const SourceFile& source, const std::vector<Token>& tokens,
                        const LintOptions& options, Diagnostics& diags) {
  if (diags.empty()) return;
  const Suppressions s = read_suppressions(tokens);
  auto& items = diags.items();
  items.erase(
      std::remove_if(items.begin(), items.end(),
                     [&](const Diagnostic& d) {
                       if (d.file != source.path || d.rule == "glsl-compile" || d.rule == "input")
                         return false;
                       if (options.disabled_rules.count(d.rule) || s.file_wide.count(d.rule))
                         return true;
                       auto it = s.by_line.find(d.line);
                       return it != s.by_line.end() && it->second.count(d.rule) > 0;
                     }),
      items.end());
}

LintResult lint_shader(const SourceFile& source, const LintOptions& options) {
  LintResult result;
  // Every rule that reads the text reads these tokens.
  const std::vector<Token> tokens = tokenize(source.text);
  if (!check_input_limits(source, tokens, result.diagnostics)) return result;
  if (options.target == Target::WebGL1)
    check_webgl_source_rules(source, tokens, result.diagnostics);
  FrontEndOptions front;
  front.target = options.target;
  result.shader = parse_shader(source, tokens, front, result.diagnostics);
  if (result.shader) {
    result.facts = collect_facts(*result.shader, source, tokens);
    if (options.target == Target::WebGL1)
      check_webgl_ast_rules(source, *result.facts, result.diagnostics);
    if (options.target != Target::GL) {
      check_lighting_rules(source, tokens, *result.shader, *result.facts, result.diagnostics);
    }
  }
  apply_suppressions(source, tokens, options, result.diagnostics);
  result.diagnostics.sort();
  return result;
}

Diagnostics lint_program(const LintResult& vertex, const LintResult& fragment,
                         const SourceFile& vertex_source, const SourceFile& fragment_source,
                         const LintOptions& options) {
  Diagnostics diags;
  if (!vertex.facts || !fragment.facts) return diags;
  check_program_rules(*vertex.facts, *fragment.facts, diags);
  apply_suppressions(vertex_source, options, diags);
  apply_suppressions(fragment_source, options, diags);
  diags.sort();
  return diags;
}

}  // namespace shadecheck::validator
