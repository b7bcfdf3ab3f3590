// The port's text after SPIRV-Cross, with the source's spelling back where rewrite_for_spirv
// changed it or SPIRV-Cross invented one (port_rewrite.h).
#include <algorithm>

#include "validator/port_rewrite.h"
#include "validator/tokens.h"

namespace shadecheck::validator::port_detail {

std::string restore_bools(const std::string& text, const SourceRewrite& rewrite);  // port_bools

namespace {

std::size_t end_offset(const Token& t) { return t.offset + t.text.size(); }

// The global declaration `in|varying ... NAME;` of each fragment input the source declared
// invariant gets `invariant` back. GLSL 1.20, 3.30 and ES 1.00 take it on an input, and Mesa
// links a program of those versions only when both stages agree on it; GLSL 4.50 and ES 3.00
// refuse it on an input, and ask no such agreement.
std::string restore_invariance(const std::string& text, const std::set<std::string>& names) {
  const auto tokens = tokenize(text);
  std::vector<std::size_t> inserts;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    if (t.in_directive || t.kind == Token::Kind::Comment) {
      if (start == i) start = i + 1;
      continue;
    }
    if (t.text == "{") ++depth;
    if (t.text == "}") --depth, start = i + 1;
    if (t.text != ";") continue;
    if (depth == 0 && start < i &&
        (tokens[start].text == "in" || tokens[start].text == "varying") &&
        names.count(std::string(tokens[i - 1].text)))
      inserts.push_back(tokens[start].offset);
    start = i + 1;
  }
  std::string out = text;
  for (auto it = inserts.rbegin(); it != inserts.rend(); ++it) out.insert(*it, "invariant ");
  // A built-in input is redeclared before the first declaration after the header's comments.
  std::string builtins;
  for (const auto& name : names) {
    if (name.starts_with("gl_")) builtins += "invariant " + name + ";\n";
  }
  if (builtins.empty()) return out;
  std::size_t at = 0;
  while (at < out.size() && (out[at] == '#' || out.compare(at, 2, "//") == 0 || out[at] == '\n')) {
    const std::size_t end = out.find('\n', at);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  out.insert(at, builtins);
  return out;
}

// `struct _11 { ... }; uniform _11 u_fog;` becomes `uniform struct { ... } u_fog;` for a
// uniform the source declared with an anonymous struct type, where SPIRV-Cross's name for the
// type appears nowhere else. Host code never sees the type's name, but the port's reflection
// would name it, where the source's names none.
std::string restore_anonymous_structs(const std::string& text, const ShaderInterface& interface) {
  std::string out = text;
  for (const auto& v : interface.variables) {
    if (v.storage != Storage::Uniform || (v.type != "struct " && !v.type.starts_with("struct [")))
      continue;
    const auto tokens = tokenize(out);
    std::string type;
    for (std::size_t i = 0; i + 2 < tokens.size(); ++i) {
      if (tokens[i].text == "uniform" && tokens[i + 2].text == v.name) type = tokens[i + 1].text;
    }
    if (type.empty()) continue;
    std::size_t uses = 0, def = 0, body_open = 0, body_close = 0, def_end = 0, use = 0;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      if (tokens[i].text != type) continue;
      ++uses;
      if (i > 0 && tokens[i - 1].text == "struct" && i + 1 < tokens.size() &&
          tokens[i + 1].text == "{") {
        def = i - 1, body_open = i + 1;
        std::size_t j = body_open;
        while (j < tokens.size() && tokens[j].text != "}") ++j;
        body_close = j;
        def_end = j + 1 < tokens.size() && tokens[j + 1].text == ";" ? j + 1 : 0;
      } else {
        use = i;
      }
    }
    if (uses != 2 || def_end == 0 || use == 0 || use < def) continue;
    const std::string body = out.substr(tokens[body_open].offset,
                                        end_offset(tokens[body_close]) - tokens[body_open].offset);
    const Token& u = tokens[use];
    std::size_t cut_end = end_offset(tokens[def_end]);
    while (cut_end < out.size() && out[cut_end] == '\n') ++cut_end;
    const std::string head = out.substr(0, tokens[def].offset);
    const std::string middle = out.substr(cut_end, u.offset - cut_end);
    out = head + middle + "struct " + body + out.substr(end_offset(u));
  }
  return out;
}

}  // namespace

std::string restore_after_cross(std::string text, const SourceRewrite& rewrite,
                                const ShaderInterface& interface, PortTarget target, Stage stage) {
  text = restore_bools(text, rewrite);
  const bool input_invariance = target == PortTarget::Glsl120 || target == PortTarget::Glsl330 ||
                                target == PortTarget::Essl100;
  if (stage == Stage::Fragment && input_invariance && !rewrite.invariant_inputs.empty()) {
    // GLSL 3.30 has no way to say it of a built-in input; 1.20 and ES 1.00 do.
    std::set<std::string> names;
    for (const auto& n : rewrite.invariant_inputs) {
      if (!n.starts_with("gl_") || target != PortTarget::Glsl330) names.insert(n);
    }
    text = restore_invariance(text, names);
  }
  return restore_anonymous_structs(text, interface);
}

}  // namespace shadecheck::validator::port_detail
