#include "runner/backend.h"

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

std::unique_ptr<Backend> make_backend(BackendKind kind, Diagnostics& diagnostics) {
  if (kind == BackendKind::Egl) return make_egl_backend(diagnostics);
  return make_osmesa_backend(kind, diagnostics);
}

bool GlBackend::initialise(BackendKind kind, const gl::Loader& loader, Diagnostics& diagnostics) {
  const std::string missing = gl::load(api_, loader);
  if (!missing.empty()) {
    diagnostics.error("", 0, 0, "backend-context", "the GL context lacks " + missing);
    return false;
  }
  info_ = gl::query_info(api_, kind, diagnostics);
  return true;
}

std::optional<FrameResult> GlBackend::draw(const DrawRequest& request, Diagnostics& diagnostics) {
  if (!make_current(diagnostics)) return std::nullopt;
  return gl::draw(api_, request, diagnostics);
}

}  // namespace shadecheck::runner
