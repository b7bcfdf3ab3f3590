// Bools in uniform storage. glslang's OpenGL SPIR-V stores a bool uniform (loose, or a member
// of a uniform struct) as OpTypeBool in UniformConstant storage, which spirv-val refuses ("If
// OpTypeBool is stored in conjunction with OpVariable, it can only be used with non-externally
// visible shader Storage Classes"). GL itself stores such a uniform as an integer and reads it
// as zero or not (glUniform1i sets it), so the port hands glslang an int (ivecN) read as
// `x != 0` (`notEqual(x, ivecN(0))`), and turns SPIRV-Cross's `x != 0` back into the bool `x`
// afterwards. The interface check then holds the port to the source's bool types.
#include <algorithm>
#include <optional>

#include "validator/port_rewrite.h"
#include "validator/tokens.h"

namespace shadecheck::validator::port_detail {

namespace {

// "bool" -> "int ", "bvec3" -> "ivec3": the integer type GL stores it as, the same length.
std::optional<std::string> as_integer(std::string_view type) {
  if (type == "bool") return std::string("int ");
  if (type.size() == 5 && type.starts_with("bvec") && type[4] >= '2' && type[4] <= '4')
    return "i" + std::string(type.substr(1));
  return std::nullopt;
}
std::optional<std::string> as_bool(std::string_view type) {
  if (type == "int") return std::string("bool");
  if (type.size() == 5 && type.starts_with("ivec") && type[4] >= '2' && type[4] <= '4')
    return "b" + std::string(type.substr(1));
  return std::nullopt;
}

bool is_precision(std::string_view s) { return s == "highp" || s == "mediump" || s == "lowp"; }

std::vector<const Token*> code_tokens(const std::vector<Token>& tokens) {
  std::vector<const Token*> code;
  for (const Token& t : tokens) {
    if (!t.in_directive && t.kind != Token::Kind::Comment) code.push_back(&t);
  }
  return code;
}

// Past the `[...]` parts after code[i].
std::size_t skip_subscripts(const std::vector<const Token*>& code, std::size_t i) {
  while (i < code.size() && code[i]->text == "[") {
    int depth = 0;
    for (; i < code.size(); ++i) {
      if (code[i]->text == "[") ++depth;
      if (code[i]->text == "]" && --depth == 0) break;
    }
    ++i;
  }
  return i;
}

std::size_t end_offset(const Token& t) { return t.offset + t.text.size(); }

// The uniforms and struct members of a bool type in `code`, each a declaration: the index of
// its type token and the names it declares. `in_struct` is the struct name, or empty.
struct Declaration {
  std::size_t type = 0;
  std::string struct_name;
  std::vector<std::string> names;
};

std::vector<Declaration> bool_declarations(const std::vector<const Token*>& code,
                                           bool integer_types) {
  std::vector<Declaration> found;
  int depth = 0;
  std::string in_struct;
  std::size_t start = 0;
  const auto typed = [&](std::string_view s) {
    return integer_types ? as_bool(s).has_value() : as_integer(s).has_value();
  };
  for (std::size_t i = 0; i < code.size(); ++i) {
    const auto s = code[i]->text;
    if (s == "{") {
      if (depth == 0 && i >= 2 && code[i - 2]->text == "struct")
        in_struct = std::string(code[i - 1]->text);
      ++depth, start = i + 1;
      continue;
    }
    if (s == "}") {
      if (--depth == 0) in_struct.clear();
      start = i + 1;
      continue;
    }
    if (s != ";") continue;
    const bool global_uniform = depth == 0 && start < i && code[start]->text == "uniform";
    const bool member = depth == 1 && !in_struct.empty();
    if (global_uniform || member) {
      std::size_t t = start + (global_uniform ? 1 : 0);
      while (t < i && is_precision(code[t]->text)) ++t;
      if (t < i && typed(code[t]->text)) {
        Declaration d{t, member ? in_struct : "", {}};
        for (std::size_t j = t + 1; j < i; ++j) {
          if (code[j]->kind == Token::Kind::Identifier && (j == t + 1 || code[j - 1]->text == ","))
            d.names.emplace_back(code[j]->text);
        }
        found.push_back(std::move(d));
      }
    }
    start = i + 1;
  }
  return found;
}

}  // namespace

std::string rewrite_bools(const std::string& text, const ShaderInterface& interface,
                          SourceRewrite& rewrite) {
  const auto tokens = tokenize(text);
  const auto code = code_tokens(tokens);
  std::vector<Edit> edits;
  std::map<std::string, std::string> loose;                           // name -> bool type
  std::map<std::string, std::map<std::string, std::string>> members;  // struct -> member -> type
  for (const auto& d : bool_declarations(code, false)) {
    for (const auto& name : d.names) {
      if (d.struct_name.empty())
        loose[name] = std::string(code[d.type]->text);
      else
        members[d.struct_name][name] = std::string(code[d.type]->text);
    }
    edits.push_back(
        {code[d.type]->offset, code[d.type]->text.size(), *as_integer(code[d.type]->text)});
  }
  if (edits.empty()) return text;
  // The struct uniforms whose type has bool members: their reads of those members are wrapped.
  std::map<std::string, std::string> struct_uniforms;  // name -> struct
  for (const auto& v : interface.variables) {
    if (v.storage != Storage::Uniform || !v.type.starts_with("struct ")) continue;
    const std::string type = v.type.substr(7, v.type.find('[') - 7);
    if (members.count(type)) struct_uniforms[v.name] = type;
  }
  for (const auto& [name, type] : loose) {
    const InterfaceVariable* v = interface.find(Storage::Uniform, name);
    if (v == nullptr) return text;  // a bool global that is no uniform: nothing to carry
  }
  for (std::size_t i = 0; i < code.size(); ++i) {
    const Token& t = *code[i];
    if (t.kind != Token::Kind::Identifier || (i > 0 && code[i - 1]->text == ".")) continue;
    const auto l = loose.find(std::string(t.text));
    const auto s = struct_uniforms.find(std::string(t.text));
    if (l == loose.end() && s == struct_uniforms.end()) continue;
    // A struct that is used otherwise than through its uniforms (a local of its type, a
    // parameter) would change type for those too: left to the error it was.
    if (i > 0 && code[i - 1]->kind == Token::Kind::Identifier && code[i - 1]->text != "return") {
      if (code[i - 1]->text == "uniform" || is_precision(code[i - 1]->text) ||
          as_integer(code[i - 1]->text) ||
          (s != struct_uniforms.end() && code[i - 1]->text == s->second))
        continue;  // its own declaration
      return text;
    }
    if (i > 0 && code[i - 1]->text == "," && l != loose.end()) {
      // Another declarator of the same declaration, or an argument: the first has a type
      // before its name in the statement; an argument is read like any other use.
      std::size_t j = i;
      while (j > 0 && code[j - 1]->text != ";" && code[j - 1]->text != "{" &&
             code[j - 1]->text != "}")
        --j;
      if (code[j]->text == "uniform") continue;
    }
    std::size_t end = skip_subscripts(code, i + 1);
    std::string wrap;
    if (l != loose.end()) {
      wrap = l->second;
    } else {
      if (end + 1 >= code.size() || code[end]->text != ".") {
        // Its declaration: `uniform S s;` or `uniform struct S { ... } s;`.
        if (i > 0 && (code[i - 1]->text == s->second || code[i - 1]->text == "}")) continue;
        return text;  // the struct read whole
      }
      const auto m = members[s->second].find(std::string(code[end + 1]->text));
      if (m == members[s->second].end()) continue;
      wrap = m->second;
      end = skip_subscripts(code, end + 2);
    }
    // Written as the comparison SPIRV-Cross writes back, with a signed zero: glslang's own
    // bool(int) compares with an unsigned one, which 1.20 and ES 1.00 cannot say.
    const bool scalar = wrap == "bool";
    edits.push_back({t.offset, 0, scalar ? "(" : "notEqual("});
    edits.push_back({end_offset(*code[end - 1]), 0,
                     scalar ? std::string(" != 0)") : ", " + *as_integer(wrap) + "(0))"});
  }
  rewrite.bool_uniforms = loose;
  rewrite.bool_members = members;
  return apply_edits(text, std::move(edits));
}

std::string restore_bools(const std::string& text, const SourceRewrite& rewrite) {
  if (rewrite.bool_uniforms.empty() && rewrite.bool_members.empty()) return text;
  const auto tokens = tokenize(text);
  const auto code = code_tokens(tokens);
  std::vector<Edit> edits;
  std::set<std::string> struct_uniforms;  // uniforms of the rewritten struct types
  for (std::size_t i = 0; i + 2 < code.size(); ++i) {
    if (code[i]->text == "uniform" && rewrite.bool_members.count(std::string(code[i + 1]->text)))
      struct_uniforms.insert(std::string(code[i + 2]->text));
  }
  for (const auto& d : bool_declarations(code, true)) {
    bool ours = false;
    for (const auto& name : d.names) {
      ours |= d.struct_name.empty() ? rewrite.bool_uniforms.count(name) > 0
                                    : rewrite.bool_members.count(d.struct_name) &&
                                          rewrite.bool_members.at(d.struct_name).count(name);
    }
    if (!ours) continue;
    edits.push_back(
        {code[d.type]->offset, code[d.type]->text.size(), *as_bool(code[d.type]->text)});
    if (d.type > 0 && is_precision(code[d.type - 1]->text))  // a bool has no precision
      edits.push_back({code[d.type - 1]->offset, code[d.type - 1]->text.size() + 1, ""});
  }
  for (std::size_t i = 0; i < code.size(); ++i) {
    const Token& t = *code[i];
    if (t.kind != Token::Kind::Identifier || (i > 0 && code[i - 1]->text == ".")) continue;
    const bool loose = rewrite.bool_uniforms.count(std::string(t.text)) > 0;
    if (!loose && !struct_uniforms.count(std::string(t.text))) continue;
    std::size_t end = skip_subscripts(code, i + 1);
    if (!loose) {
      if (end + 1 >= code.size() || code[end]->text != ".") continue;
      end = skip_subscripts(code, end + 2);
    }
    // `x != 0` is how SPIRV-Cross reads an int as a bool; `notEqual(x, ivecN(0))` a vector.
    if (end + 1 < code.size() && code[end]->text == "!=" && code[end + 1]->text == "0") {
      edits.push_back({end_offset(*code[end - 1]),
                       end_offset(*code[end + 1]) - end_offset(*code[end - 1]), ""});
    } else if (i >= 2 && code[i - 1]->text == "(" && code[i - 2]->text == "notEqual" &&
               end + 6 < code.size() && code[end]->text == "," && as_bool(code[end + 1]->text) &&
               code[end + 2]->text == "(" && code[end + 3]->text == "0" &&
               code[end + 4]->text == ")" && code[end + 5]->text == ")") {
      edits.push_back({code[i - 2]->offset, t.offset - code[i - 2]->offset, ""});
      edits.push_back({end_offset(*code[end - 1]),
                       end_offset(*code[end + 5]) - end_offset(*code[end - 1]), ""});
    }
  }
  return apply_edits(text, std::move(edits));
}

}  // namespace shadecheck::validator::port_detail
