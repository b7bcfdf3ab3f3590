// Compiling and linking a program on the driver, and drawing it, in a context of a chosen
// profile and version: the proof that a ported shader (validator/port.h) is accepted by a real
// GL implementation in a context of the version it targets (core profile for GLSL 3.30 and
// 4.50), not only by glslang, and (`check --port`) that it draws there what its source draws.
//
// Like run_isolated (runner/isolated_run.h), every context lives in a child process: a process
// can use only one OSMesa Gallium driver, the caller must never make a GL context itself, and
// a driver crash must end one request, not the caller. The same precondition holds: call it
// from a process that has made no GL context and runs no other threads at the time.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/diagnostic.h"
#include "runner/backend.h"
#include "runner/isolated_run.h"

namespace shadecheck::runner {

enum class GlProfile { Compatibility, Core };

std::string_view to_string(GlProfile profile);  // "compatibility", "core"

struct ProgramCheckRequest {
  // The context asked for. Mesa hands back the highest version it has of that profile
  // (llvmpipe: 4.5 of both; softpipe: 3.3), which accepts every lower #version.
  GlProfile profile = GlProfile::Compatibility;
  int major_version = 2;
  int minor_version = 1;
  // Either stage may be empty: then the other is compiled alone and nothing is linked.
  std::string vertex_source;
  std::string fragment_source;
  std::string vertex_file;  // labels the driver's messages
  std::string fragment_file;
  // When set, the program is drawn instead, exactly as run_isolated draws a request, but in
  // this context: the draw's own sources and file labels are used (the four fields above are
  // not), and the result carries the frame and the context's BackendInfo, its precision
  // canaries measured in that context.
  std::optional<DrawRequest> draw;
};

struct ProgramCheckResult {
  // Ok: compiled (and linked when both stages were given). Failed: the context could not be
  // made, or the driver refused a stage or the link (its log is in diagnostics). Timeout,
  // Crashed, OutOfMemory: as for run_isolated.
  RunStatus status = RunStatus::Crashed;
  std::string gl_version;    // GL_VERSION of the context that compiled it
  std::string glsl_version;  // GL_SHADING_LANGUAGE_VERSION
  std::string renderer;      // GL_RENDERER ("llvmpipe (LLVM 15.0.6, 256 bits)")
  // For a request with a draw: the frame (exactly when Ok) and what the context measured
  // (when the child got as far as making it).
  std::optional<FrameResult> frame;
  std::optional<BackendInfo> info;
  // The driver's compile log per stage ("backend-compile", at the file's line), its link log
  // ("backend-link"), "backend-context" when the context could not be made, and the fault
  // rules of run_isolated ("backend-timeout", "backend-crashed", "backend-out-of-memory").
  Diagnostics diagnostics;
};

// Runs the requests in order on OSMesa (kind Llvmpipe or Softpipe; Egl is refused with a
// "backend-context" error), limits.requests_per_child to a child process. One result per
// request, in order; a fault costs only the request it hit, and the requests after it go to
// a fresh child.
std::vector<ProgramCheckResult> compile_and_link(BackendKind kind,
                                                 const std::vector<ProgramCheckRequest>& requests,
                                                 const IsolationLimits& limits = {});

}  // namespace shadecheck::runner
