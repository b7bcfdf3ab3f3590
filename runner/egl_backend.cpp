// A surfaceless EGL context (EGL_MESA_platform_surfaceless): no window system, no pbuffer;
// all drawing goes to framebuffer objects as with OSMesa. This is the path that survives
// Mesa 25.1's removal of OSMesa, and on a machine with a GPU, Mesa's EGL reaches its driver.
// On a machine without one, Mesa falls back to swrast, honouring GALLIUM_DRIVER (which an
// earlier OSMesa backend of this process will have set).
#include "runner/gl/gl_backend.h"

#if SHADECHECK_HAVE_EGL

#include <cstdio>
#include <mutex>
#include <string_view>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "runner/gl/shared_library.h"

namespace shadecheck::runner {

namespace {

// Mesa hands every caller the same EGLDisplay for the surfaceless platform, and eglTerminate
// would tear it down under every other backend: count users and terminate with the last.
std::mutex g_display_mutex;
int g_display_users = 0;

// The EGL entry points the backend calls, from libEGL opened at run time.
struct EglApi {
  decltype(&::eglGetError) GetError = nullptr;
  decltype(&::eglQueryString) QueryString = nullptr;
  decltype(&::eglGetProcAddress) GetProcAddress = nullptr;
  decltype(&::eglInitialize) Initialize = nullptr;
  decltype(&::eglTerminate) Terminate = nullptr;
  decltype(&::eglBindAPI) BindAPI = nullptr;
  decltype(&::eglCreateContext) CreateContext = nullptr;
  decltype(&::eglDestroyContext) DestroyContext = nullptr;
  decltype(&::eglMakeCurrent) MakeCurrent = nullptr;
  decltype(&::eglGetCurrentContext) GetCurrentContext = nullptr;
};

// Null, with the reason in `failure`, when libEGL or one of its entry points is missing.
const EglApi* egl_api(std::string& failure) {
  static EglApi api;
  static std::string why;
  static std::once_flag once;
  std::call_once(once, [] {
    void* library = gl::open_shared_library("libEGL.so.1", why);
    if (library == nullptr) return;
    const bool ok = gl::load_function(library, "eglGetError", api.GetError) &&
                    gl::load_function(library, "eglQueryString", api.QueryString) &&
                    gl::load_function(library, "eglGetProcAddress", api.GetProcAddress) &&
                    gl::load_function(library, "eglInitialize", api.Initialize) &&
                    gl::load_function(library, "eglTerminate", api.Terminate) &&
                    gl::load_function(library, "eglBindAPI", api.BindAPI) &&
                    gl::load_function(library, "eglCreateContext", api.CreateContext) &&
                    gl::load_function(library, "eglDestroyContext", api.DestroyContext) &&
                    gl::load_function(library, "eglMakeCurrent", api.MakeCurrent) &&
                    gl::load_function(library, "eglGetCurrentContext", api.GetCurrentContext);
    if (!ok) why = "libEGL.so.1 lacks an EGL 1.5 entry point the runner needs";
  });
  failure = why;
  return why.empty() ? &api : nullptr;
}

class EglBackend final : public GlBackend {
 public:
  explicit EglBackend(const EglApi& api) : egl_(api) {}

  ~EglBackend() override {
    if (display_ == EGL_NO_DISPLAY) return;
    if (context_ != EGL_NO_CONTEXT) {
      if (egl_.GetCurrentContext() == context_)
        egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      egl_.DestroyContext(display_, context_);
    }
    const std::lock_guard lock(g_display_mutex);
    if (--g_display_users == 0) egl_.Terminate(display_);
  }

  bool create(int glsl_es_version, Diagnostics& diagnostics) {
    const char* client = egl_.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (client == nullptr ||
        std::string_view(client).find("EGL_MESA_platform_surfaceless") == std::string_view::npos)
      return fail("EGL has no EGL_MESA_platform_surfaceless", diagnostics);
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        egl_.GetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr)
      return fail("EGL has no eglGetPlatformDisplayEXT", diagnostics);
    EGLDisplay display =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !egl_.Initialize(display, &major, &minor))
      return fail("eglInitialize failed on the surfaceless platform (" + egl_error() + ")",
                  diagnostics);
    {
      const std::lock_guard lock(g_display_mutex);
      ++g_display_users;
    }
    display_ = display;
    if (!egl_.BindAPI(EGL_OPENGL_API))
      return fail("egl_.BindAPI(EGL_OPENGL_API) failed", diagnostics);
    // Compatibility profile, as with OSMesa: #version 100 shaders compile there.
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 3,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                 EGL_NONE};
    // EGL_KHR_no_config_context: without a surface there is nothing for a config to describe.
    context_ = egl_.CreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT)
      return fail("eglCreateContext failed (" + egl_error() + ")", diagnostics);
    if (!make_current(diagnostics)) return false;
    return initialise(
        BackendKind::Egl, [this](const char* name) { return egl_.GetProcAddress(name); },
        glsl_es_version, diagnostics);
  }

 protected:
  bool make_current(Diagnostics& diagnostics) override {
    if (egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return true;
    return fail("eglMakeCurrent without a surface failed (" + egl_error() + ")", diagnostics);
  }

 private:
  std::string egl_error() const {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(egl_.GetError()));
    return buf;
  }

  static bool fail(const std::string& message, Diagnostics& diagnostics) {
    diagnostics.error("", 0, 0, "backend-context", message);
    return false;
  }

  const EglApi& egl_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<Backend> make_egl_backend(int glsl_es_version, Diagnostics& diagnostics) {
  std::string failure;
  const EglApi* api = egl_api(failure);
  if (api == nullptr) {
    diagnostics.error("", 0, 0, "backend-context", "cannot load EGL: " + failure);
    return nullptr;
  }
  auto backend = std::make_unique<EglBackend>(*api);
  if (!backend->create(glsl_es_version, diagnostics)) return nullptr;
  return backend;
}

}  // namespace shadecheck::runner

#else  // built without libEGL

namespace shadecheck::runner {

std::unique_ptr<Backend> make_egl_backend(int /*glsl_es_version*/, Diagnostics& diagnostics) {
  diagnostics.error("", 0, 0, "backend-context",
                    "this build has no EGL backend (libegl-dev was not found)");
  return nullptr;
}

}  // namespace shadecheck::runner

#endif
