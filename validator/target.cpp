#include "validator/target.h"

namespace shadecheck::validator {

std::optional<Target> target_from_name(std::string_view name) {
  if (name == "webgl1") return Target::WebGL1;
  if (name == "gles2") return Target::GLES2;
  if (name == "gl") return Target::GL;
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
  }
  return "webgl1";
}

}  // namespace shadecheck::validator
