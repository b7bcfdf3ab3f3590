#include "validator/webgl_spellings.h"

namespace shadecheck::validator {

void respell_for_glslang(const std::vector<Token>& tokens, std::string& text) {
  std::vector<const Token*> code;
  for (const Token& t : tokens) {
    if (!t.in_directive && t.kind != Token::Kind::Comment) code.push_back(&t);
    // A `//` comment continued by a backslash: glslang's GLSL ES 1.00 scanner ends it at the
    // new-line, so the lines it continues onto become blanks there (their new-lines kept).
    if (t.kind == Token::Kind::Comment && t.text.starts_with("//") &&
        t.text.find('\n') != std::string_view::npos) {
      for (std::size_t i = 0; i < t.text.size(); ++i)
        if (t.text[i] != '\n') text[t.offset + i] = ' ';
    }
  }
  for (std::size_t i = 0; i + 1 < code.size(); ++i) {
    if (code[i]->text != "for" || code[i + 1]->text != "(") continue;
    // The header's third part: after its second ';' at the header's own depth, up to ')'.
    int depth = 0, semicolons = 0;
    std::size_t j = i + 1;
    for (; j < code.size(); ++j) {
      const auto s = code[j]->text;
      if (s == "(") ++depth;
      if (s == ")" && --depth == 0) break;
      if (s == ";" && depth == 1 && ++semicolons == 2) break;
    }
    if (semicolons != 2 || j + 3 >= code.size()) continue;
    const Token& op = *code[j + 1];
    const Token& index = *code[j + 2];
    if ((op.text != "++" && op.text != "--") || index.kind != Token::Kind::Identifier ||
        code[j + 3]->text != ")" || op.line != index.line ||
        index.offset != op.offset + op.text.size())
      continue;
    // "++i" -> "i++": the same bytes in another order, on the same line.
    const std::string replacement = std::string(index.text) + std::string(op.text);
    text.replace(op.offset, replacement.size(), replacement);
  }
}

const char* webgl1_preamble() {
  return "#extension GL_EXT_shader_non_constant_global_initializers : enable\n";
}

}  // namespace shadecheck::validator
