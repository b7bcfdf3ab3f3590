#include "validator/target.h"

#include <charconv>

namespace shadecheck::validator {

std::optional<Target> target_from_name(std::string_view name) {
  if (name == "webgl1") return Target::WebGL1;
  if (name == "gles2") return Target::GLES2;
  if (name == "gl") return Target::GL;
  if (name == "webgl2") return Target::WebGL2;
  if (name == "gles3") return Target::GLES3;
  return std::nullopt;
}

std::string_view to_string(Target target) {
  switch (target) {
    case Target::WebGL1:
      return "webgl1";
    case Target::GLES2:
      return "gles2";
    case Target::GL:
      return "gl";
    case Target::WebGL2:
      return "webgl2";
    case Target::GLES3:
      return "gles3";
  }
  return "webgl1";
}

bool is_webgl(Target target) { return target == Target::WebGL1 || target == Target::WebGL2; }
bool is_es3(Target target) { return target == Target::WebGL2 || target == Target::GLES3; }

Target for_es_version(Target target, bool es3) {
  if (target == Target::GL) return target;
  if (is_webgl(target)) return es3 ? Target::WebGL2 : Target::WebGL1;
  return es3 ? Target::GLES3 : Target::GLES2;
}

int declared_version(const std::vector<Token>& tokens) {
  for (std::size_t i = 0; i + 2 < tokens.size(); ++i) {
    if (tokens[i].kind != Token::Kind::Hash || tokens[i + 1].text != "version") continue;
    const Token& number = tokens[i + 2];
    if (number.line != tokens[i].line) return 100;
    int version = 100;
    std::from_chars(number.text.data(), number.text.data() + number.text.size(), version);
    return version;
  }
  return 100;
}

}  // namespace shadecheck::validator
