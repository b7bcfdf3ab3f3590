#include <algorithm>
#include <array>
#include <set>
#include <string>

#include <fmt/format.h>

#include "validator/rules.h"
#include "validator/tokens.h"

namespace shadecheck::validator {

namespace {

// WebGL 1.0 section 6.21 (Maximum GLSL Token Size) and 6.22 (identifier / location lengths).
constexpr std::size_t kMaxTokenLength = 256;

// The extensions a WebGL 1 shader may name (WebGL extension registry, GLSL side).
constexpr std::array<std::string_view, 4> kWebGL1Extensions = {
    "GL_OES_standard_derivatives", "GL_EXT_shader_texture_lod", "GL_EXT_frag_depth",
    "GL_EXT_draw_buffers"};

bool has_reserved_prefix(std::string_view name) {
  return name.starts_with("webgl_") || name.starts_with("_webgl_");
}

std::vector<const Token*> directive_tokens(const std::vector<Token>& tokens, std::size_t hash) {
  std::vector<const Token*> out;
  for (std::size_t i = hash + 1;
       i < tokens.size() && tokens[i].in_directive && tokens[i].line == tokens[hash].line; ++i) {
    if (tokens[i].kind != Token::Kind::Comment) out.push_back(&tokens[i]);
  }
  return out;
}

void check_directive(const SourceFile& source, const std::vector<Token>& tokens, std::size_t hash,
                     bool seen_code, Diagnostics& diags) {
  const auto words = directive_tokens(tokens, hash);
  if (words.empty()) return;
  const std::string_view name = words[0]->text;
  const Token& at = tokens[hash];
  if (name == "version") {
    if (words.size() < 2 || words[1]->text != "100" || words.size() > 2) {
      diags.error(source.path, at.line, at.column, "webgl-version",
                  "WebGL 1 accepts only '#version 100' (GLSL ES 1.00)");
    }
    if (seen_code) {
      diags.error(source.path, at.line, at.column, "webgl-version",
                  "#version must come before anything else but comments and white space");
    }
  } else if (name == "define" && words.size() >= 2) {
    const Token& macro = *words[1];
    if (macro.text.size() > kMaxTokenLength) {
      diags.error(source.path, macro.line, macro.column, "webgl-identifier-length",
                  fmt::format("macro name is {} characters; WebGL 1 allows at most {}",
                              macro.text.size(), kMaxTokenLength));
    }
    if (has_reserved_prefix(macro.text)) {
      diags.error(
          source.path, macro.line, macro.column, "webgl-reserved-prefix",
          fmt::format("macro '{}' uses a prefix WebGL reserves (webgl_, _webgl_)", macro.text));
    }
  } else if (name == "extension" && words.size() >= 4) {
    const Token& ext = *words[1];
    const std::string_view behaviour = words[3]->text;
    const bool known = std::find(kWebGL1Extensions.begin(), kWebGL1Extensions.end(), ext.text) !=
                       kWebGL1Extensions.end();
    if (!known && ext.text != "all") {
      const bool fatal = behaviour == "require" || behaviour == "enable";
      diags.add({fatal && behaviour == "require" ? Severity::Error : Severity::Warning, source.path,
                 ext.line, ext.column, "webgl-extension",
                 fmt::format("extension '{}' is not a WebGL 1 shader extension", ext.text)});
    }
  }
}

// Which tokens the preprocessor keeps. Text in a group that #if 0, #ifdef of an undefined name
// and the like remove is not shader code: WebGL 1.0 section 6.19 accepts any character there.
// Conditions it cannot evaluate count as true, so such text is still checked.
class ConditionalGroups {
 public:
  ConditionalGroups() {
    for (auto name : {"GL_ES", "__VERSION__", "__LINE__", "__FILE__", "GL_FRAGMENT_PRECISION_HIGH"})
      defined_.insert(name);
    for (auto ext : kWebGL1Extensions) defined_.insert(std::string(ext));
  }
  bool active() const { return stack_.empty() || stack_.back().active; }

  // Takes one directive's words (after '#'); returns false for anything but a conditional.
  bool apply(const std::vector<const Token*>& words) {
    const std::string_view d = words.empty() ? std::string_view{} : words[0]->text;
    const bool parent = active();
    if (d == "ifdef" || d == "ifndef" || d == "if") {
      const bool cond = d == "if" ? evaluate(words)
                                  : (words.size() > 1 &&
                                     defined_.count(std::string(words[1]->text))) == (d == "ifdef");
      stack_.push_back({parent, parent && cond, cond});
    } else if (d == "elif" && !stack_.empty()) {
      auto& g = stack_.back();
      const bool cond = !g.taken && evaluate(words);
      g.active = g.parent && cond;
      g.taken = g.taken || cond;
    } else if (d == "else" && !stack_.empty()) {
      auto& g = stack_.back();
      g.active = g.parent && !g.taken;
      g.taken = true;
    } else if (d == "endif" && !stack_.empty()) {
      stack_.pop_back();
    } else {
      if (active() && d == "define" && words.size() > 1)
        defined_.insert(std::string(words[1]->text));
      if (active() && d == "undef" && words.size() > 1) defined_.erase(std::string(words[1]->text));
      return false;
    }
    return true;
  }

 private:
  struct Group {
    bool parent, active, taken;
  };
  // "0", "1", "defined X", "defined(X)", "!defined X"; anything else is taken as true.
  bool evaluate(const std::vector<const Token*>& words) const {
    std::vector<std::string_view> w;
    for (std::size_t i = 1; i < words.size(); ++i) {
      if (words[i]->text != "(" && words[i]->text != ")") w.push_back(words[i]->text);
    }
    bool negate = !w.empty() && w[0] == "!";
    if (negate) w.erase(w.begin());
    bool value = true;
    if (w.size() == 1 && w[0] == "0")
      value = false;
    else if (w.size() == 2 && w[0] == "defined")
      value = defined_.count(std::string(w[1])) > 0;
    else if (w.size() != 1)
      return true;
    return negate ? !value : value;
  }
  std::vector<Group> stack_;
  std::set<std::string, std::less<>> defined_;
};

}  // namespace

void check_webgl_source_rules(const SourceFile& source, const std::vector<Token>& tokens,
                              Diagnostics& diags) {
  bool seen_code = false;
  std::set<std::string_view> reported;  // one diagnostic per name, at its first appearance
  ConditionalGroups groups;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    if (t.kind == Token::Kind::Hash && groups.apply(directive_tokens(tokens, i))) {
      seen_code = true;
      continue;
    }
    if (!groups.active()) continue;
    switch (t.kind) {
      case Token::Kind::Comment:
        break;  // any character is allowed in comments (WebGL 1.0 section 6.19)
      case Token::Kind::Hash:
        check_directive(source, tokens, i, seen_code, diags);
        seen_code = true;
        break;
      case Token::Kind::Invalid:
        diags.error(source.path, t.line, t.column, "webgl-character-set",
                    fmt::format("character '{}' is outside the GLSL ES source character set "
                                "(allowed only in comments)",
                                t.text));
        seen_code = true;
        break;
      case Token::Kind::Identifier: {
        seen_code = true;
        if (t.in_directive) break;  // macros: with their #define
        const bool too_long = t.text.size() > kMaxTokenLength;
        if (!too_long && !has_reserved_prefix(t.text)) break;
        if (!reported.insert(t.text).second) break;
        if (too_long) {
          diags.error(source.path, t.line, t.column, "webgl-identifier-length",
                      fmt::format("identifier is {} characters; WebGL 1 allows at most {}",
                                  t.text.size(), kMaxTokenLength));
        } else {
          diags.error(source.path, t.line, t.column, "webgl-reserved-prefix",
                      fmt::format("identifier '{}' uses a prefix WebGL reserves (webgl_, _webgl_)",
                                  t.text));
        }
        break;
      }
      default:
        seen_code = true;
        break;
    }
  }
}

}  // namespace shadecheck::validator
