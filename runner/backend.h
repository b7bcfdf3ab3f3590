// The GL engine behind every numeric check, as an abstract interface (in the manner of amber's
// Engine): OSMesa today, a surfaceless-EGL context beside it, because OSMesa is gone from
// Mesa 25.1. Plain C++ types only; GL stays inside runner/*.cpp.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "report/diagnostic.h"
#include "runner/draw_request.h"

namespace shadecheck::runner {

// Llvmpipe and Softpipe are OSMesa with GALLIUM_DRIVER set before the first context.
// Mesa creates OSMesa's pipe screen once per process, at the first OSMesaCreateContext*, and
// keeps it: a later context with GALLIUM_DRIVER changed still gets the first driver. So one
// process uses one OSMesa driver; make_backend refuses a second, different one, and callers
// that need both run each in its own process.
// Egl is a surfaceless EGL display (EGL_MESA_platform_surfaceless): whatever driver Mesa's EGL
// picks there (a GPU's when one is visible, else swrast honouring GALLIUM_DRIVER as given by
// the environment). It exists only where the build found libEGL.
enum class BackendKind { Llvmpipe, Softpipe, Egl };

std::string_view to_string(BackendKind kind);
std::optional<BackendKind> backend_kind_from_string(std::string_view name);
bool backend_available(BackendKind kind);  // false for Egl when built without libEGL

// glGetShaderPrecisionFormat's answer: range as log2 of the magnitudes, precision in bits.
struct PrecisionFormat {
  int range_min = 0;
  int range_max = 0;
  int precision = 0;
  bool queried = false;  // false when the context did not answer
};

// Per shader stage: what the driver claims, and what canary shaders measured. A canary adds
// 2^-k to 1 (both uniforms, so nothing constant-folds) for k = 8..24 and reads back whether
// the sum still exceeds 1; the measured bits are the largest k that survived. 7 means even
// k = 8 was lost; -1 means the measurement failed.
struct StagePrecision {
  PrecisionFormat low_float;
  PrecisionFormat medium_float;
  PrecisionFormat high_float;
  int lowp_mantissa_bits = -1;
  int mediump_mantissa_bits = -1;
  int highp_mantissa_bits = -1;
};

// What was run, for the report: enough to tell two machines' results apart.
struct BackendInfo {
  BackendKind kind = BackendKind::Llvmpipe;
  std::string renderer;
  std::string version;
  std::string vendor;
  std::string shading_language_version;
  int subpixel_bits = 0;
  int max_renderbuffer_size = 0;
  // Whether the context compiles `#version 300 es` (WebGL 2's shaders), and what says so (an
  // OpenGL ES 3 context, GL_ARB_ES3_compatibility, OpenGL 4.3) or why not.
  bool compiles_es300 = false;
  std::string es300_support;
  // The GLSL ES version the canaries below were written in: that of the program drawn (100 or
  // 300). Where the context cannot compile 300 es they are not run and stay -1.
  int glsl_es_version = 100;
  StagePrecision vertex;
  StagePrecision fragment;
};

// One GL context. Use a Backend from one thread at a time: each draw makes its context current
// on the calling thread. Several backends of the same kind may coexist in a process.
// llvmpipe computes mediump (and lowp) in fp16 on CPUs with F16C; setting
// GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 in the environment before the first context makes it fp32.
// BackendInfo's canaries record which of the two happened.
class Backend {
 public:
  virtual ~Backend() = default;
  Backend(const Backend&) = delete;
  Backend& operator=(const Backend&) = delete;

  virtual const BackendInfo& info() const = 0;

  // Compiles, links and binds the request, draws it into a float framebuffer and captures the
  // vertex outputs. Returns nullopt exactly when it added an error to `diagnostics`; warnings
  // (unused inputs) may come with a result. Leaves no GL object behind either way.
  virtual std::optional<FrameResult> draw(const DrawRequest& request, Diagnostics& diagnostics) = 0;

 protected:
  Backend() = default;
};

// Creates the context headless and measures BackendInfo (including the canaries, a few tens
// of milliseconds, written in `glsl_es_version`: that of the programs it will draw, 100 or 300).
// Returns nullptr with an error diagnostic when the context cannot be made, the driver is not
// the one asked for, or this process already made an OSMesa context with the other Gallium
// driver.
std::unique_ptr<Backend> make_backend(BackendKind kind, Diagnostics& diagnostics,
                                      int glsl_es_version = 100);

// The GLSL ES version a shader's source names: 300 for `#version 300 es`, 100 for `#version 100`
// or none (WebGL 1's default), 0 for any other version (desktop GLSL, such as a port's).
int glsl_es_version_of(std::string_view source);

}  // namespace shadecheck::runner
