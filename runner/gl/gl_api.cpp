#include "runner/gl/gl_api.h"

#include <cstdio>

namespace shadecheck::runner::gl {

std::string load(Api& api, const Loader& loader) {
  std::string missing;
  // reinterpret_cast between function pointer types is exact here: the loader hands back
  // the entry point erased to void(*)(), and we restore its declared type.
#define SHADECHECK_GL_LOAD(name)                                       \
  api.name = reinterpret_cast<decltype(api.name)>(loader("gl" #name)); \
  if (api.name == nullptr) missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
  SHADECHECK_GL_FUNCTIONS(SHADECHECK_GL_LOAD)
#undef SHADECHECK_GL_LOAD
  return missing;
}

std::string error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    default: {
      char buf[16];
      std::snprintf(buf, sizeof buf, "0x%04X", error);
      return buf;
    }
  }
}

}  // namespace shadecheck::runner::gl
