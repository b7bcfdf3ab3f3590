// OSMesa contexts on Mesa's Gallium software drivers (llvmpipe, softpipe).
//
// Driver choice: OSMesa builds its pipe screen once per process, at the first
// OSMesaCreateContext*, from GALLIUM_DRIVER as it is then; later contexts share that screen.
// Checked on Mesa 22.3.6: llvmpipe first, then GALLIUM_DRIVER=softpipe and a new context
// still reports "llvmpipe", and the other way round. So the first OSMesa backend of a
// process fixes the driver, and asking for the other one is refused here rather than
// silently handing back the wrong renderer.
#include <array>
#include <cstdlib>
#include <mutex>

#include "runner/gl/gl_backend.h"
#include "runner/gl/osmesa_api.h"
#include "runner/gl/shared_library.h"

namespace shadecheck::runner {

namespace {

std::mutex g_driver_mutex;
std::optional<BackendKind> g_driver;  // the Gallium driver this process's OSMesa is bound to

class OsmesaBackend final : public GlBackend {
 public:
  ~OsmesaBackend() override {
    if (context_ == nullptr) return;
    if (api_->GetCurrentContext() == context_) api_->MakeCurrent(nullptr, nullptr, 0, 0, 0);
    api_->DestroyContext(context_);
  }

  bool create(BackendKind kind, int glsl_es_version, Diagnostics& diagnostics) {
    api_ = osmesa_api(diagnostics);
    if (api_ == nullptr) return false;
    // Compatibility profile: #version 100 shaders compile there (ARB_ES2_compatibility), and
    // asking for 3.0 gets the highest the driver has (llvmpipe 4.5, softpipe 3.3). No depth
    // bits: all drawing goes to a framebuffer object; the OSMesa buffer only makes the context
    // current.
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              0,
                              0};
    context_ = api_->CreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) {
      diagnostics.error("", 0, 0, "backend-context",
                        "OSMesaCreateContextAttribs failed for " + std::string(to_string(kind)));
      return false;
    }
    if (!make_current(diagnostics)) return false;
    if (!initialise(
            kind, [this](const char* name) { return api_->GetProcAddress(name); }, glsl_es_version,
            diagnostics))
      return false;
    if (info().renderer.find(to_string(kind)) == std::string::npos) {
      diagnostics.error("", 0, 0, "backend-driver-mismatch",
                        "asked OSMesa for " + std::string(to_string(kind)) +
                            " but the context is '" + info().renderer + "'");
      return false;
    }
    return true;
  }

 protected:
  bool make_current(Diagnostics& diagnostics) override {
    if (api_->MakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) return true;
    diagnostics.error("", 0, 0, "backend-context", "OSMesaMakeCurrent failed");
    return false;
  }

 private:
  const OsmesaApi* api_ = nullptr;
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> buffer_{};  // 1x1 RGBA: never drawn into
};

}  // namespace

const OsmesaApi* osmesa_api(Diagnostics& diagnostics) {
  static OsmesaApi api;
  static std::string failure;
  static std::once_flag once;
  std::call_once(once, [] {
    // The soname of Mesa's OSMesa ABI since Mesa 10 (Debian: libosmesa6).
    void* library = gl::open_shared_library("libOSMesa.so.8", failure);
    if (library == nullptr) return;
    const bool ok =
        gl::load_function(library, "OSMesaCreateContextAttribs", api.CreateContextAttribs) &&
        gl::load_function(library, "OSMesaDestroyContext", api.DestroyContext) &&
        gl::load_function(library, "OSMesaMakeCurrent", api.MakeCurrent) &&
        gl::load_function(library, "OSMesaGetCurrentContext", api.GetCurrentContext) &&
        gl::load_function(library, "OSMesaGetProcAddress", api.GetProcAddress);
    if (!ok) failure = "libOSMesa.so.8 lacks an OSMesa entry point the runner needs";
  });
  if (!failure.empty()) {
    diagnostics.error("", 0, 0, "backend-context", "cannot load OSMesa: " + failure);
    return nullptr;
  }
  return &api;
}

std::unique_ptr<Backend> make_osmesa_backend(BackendKind kind, int glsl_es_version,
                                             Diagnostics& diagnostics) {
  {
    const std::lock_guard lock(g_driver_mutex);
    if (g_driver && *g_driver != kind) {
      diagnostics.error("", 0, 0, "backend-driver-locked",
                        "this process already uses OSMesa with " +
                            std::string(to_string(*g_driver)) +
                            "; Mesa fixes the Gallium driver at the first OSMesa context, so run " +
                            std::string(to_string(kind)) + " in a separate process");
      return nullptr;
    }
    if (!g_driver) {
      // Must precede the first context; after it Mesa no longer reads the variable.
      setenv("GALLIUM_DRIVER", std::string(to_string(kind)).c_str(), 1);
      g_driver = kind;
    }
  }
  auto backend = std::make_unique<OsmesaBackend>();
  if (!backend->create(kind, glsl_es_version, diagnostics)) return nullptr;
  return backend;
}

}  // namespace shadecheck::runner
