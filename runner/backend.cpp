#include "runner/backend.h"

#include <algorithm>
#include <cctype>

#include "runner/gl/gl_backend.h"

namespace shadecheck::runner {

std::string_view to_string(BackendKind kind) {
  switch (kind) {
    case BackendKind::Llvmpipe:
      return "llvmpipe";
    case BackendKind::Softpipe:
      return "softpipe";
    case BackendKind::Egl:
      return "egl";
  }
  return "?";
}

std::optional<BackendKind> backend_kind_from_string(std::string_view name) {
  for (BackendKind kind : {BackendKind::Llvmpipe, BackendKind::Softpipe, BackendKind::Egl})
    if (name == to_string(kind)) return kind;
  return std::nullopt;
}

bool backend_available(BackendKind kind) {
#if SHADECHECK_HAVE_EGL
  (void)kind;
  return true;
#else
  return kind != BackendKind::Egl;
#endif
}

int glsl_es_version_of(std::string_view source) {
  std::size_t at = 0;
  // Whitespace and comments may come before #version (GLSL ES 3.00 section 3.4).
  while (at < source.size()) {
    if (std::isspace(static_cast<unsigned char>(source[at])) != 0) {
      ++at;
    } else if (source.substr(at, 2) == "//") {
      at = source.find('\n', at);
    } else if (source.substr(at, 2) == "/*") {
      at = source.find("*/", at + 2);
      if (at != std::string_view::npos) at += 2;
    } else {
      break;
    }
  }
  if (at >= source.size() || source[at] != '#') return 100;
  ++at;
  while (at < source.size() && (source[at] == ' ' || source[at] == '\t')) ++at;
  if (source.substr(at, 7) != "version") return 100;
  at += 7;
  const std::size_t line_end = std::min(source.find('\n', at), source.size());
  std::string_view rest = source.substr(at, line_end - at);
  int number = 0;
  std::size_t i = rest.find_first_not_of(" \t");
  if (i == std::string_view::npos) return 0;
  for (; i < rest.size() && std::isdigit(static_cast<unsigned char>(rest[i])) != 0; ++i)
    number = number * 10 + (rest[i] - '0');
  rest = rest.substr(i);
  const std::size_t profile = rest.find_first_not_of(" \t\r");
  const bool es = profile != std::string_view::npos && rest.substr(profile, 2) == "es";
  if (number == 100 && !es) return 100;
  if (number == 300 && es) return 300;
  return 0;
}

std::unique_ptr<Backend> make_backend(BackendKind kind, Diagnostics& diagnostics,
                                      int glsl_es_version) {
  if (kind == BackendKind::Egl) return make_egl_backend(glsl_es_version, diagnostics);
  return make_osmesa_backend(kind, glsl_es_version, diagnostics);
}

bool GlBackend::initialise(BackendKind kind, const gl::Loader& loader, int glsl_es_version,
                           Diagnostics& diagnostics) {
  const std::string missing = gl::load(api_, loader);
  if (!missing.empty()) {
    diagnostics.error("", 0, 0, "backend-context", "the GL context lacks " + missing);
    return false;
  }
  info_ = gl::query_info(api_, kind, glsl_es_version, diagnostics);
  return true;
}

std::optional<FrameResult> GlBackend::draw(const DrawRequest& request, Diagnostics& diagnostics) {
  if (!make_current(diagnostics)) return std::nullopt;
  return gl::draw(api_, request, diagnostics);
}

}  // namespace shadecheck::runner
