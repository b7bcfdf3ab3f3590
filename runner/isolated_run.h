// Draws in child processes, one per request, so that what a hostile shader does to glslang or
// Mesa (a crash, an endless loop, a runaway allocation) ends one child and is reported as that
// program's result, and so that one caller can use llvmpipe and softpipe side by side (Mesa
// fixes OSMesa's Gallium driver per process at the first context; see runner/backend.h).
//
// Precondition: call it from a process that has made NO GL context (no make_backend before)
// and runs no other threads at the time. The child is a plain fork() of the caller, not a
// fresh exec: it inherits the caller's memory, and Mesa's state (its driver choice, llvmpipe's
// worker threads) does not survive a fork in a usable way. The parent side never touches GL.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "isolation/sanitizer.h"
#include "report/diagnostic.h"
#include "runner/backend.h"
#include "runner/draw_request.h"

namespace shadecheck::runner {

using isolation::kAddressSanitizerBuild;

struct IsolationLimits {
  // Wall clock per request, counted from the fork for a child's first request (so it covers
  // make_backend, whose canaries take 0.1 to 0.2 s on llvmpipe, 0.3 to 0.5 s on softpipe) and
  // from the previous result for the others.
  double timeout_seconds = 5.0;
  // RLIMIT_AS of the child; 0 leaves it unlimited. 0 by default in an AddressSanitizer build
  // (the asan preset, docs/sanitizers.md): ASan reserves terabytes of address space up front,
  // and a fork of it under any such limit fails its first fresh mapping.
  std::size_t address_space_bytes = kAddressSanitizerBuild ? 0 : 4ull << 30;
  // 1: a child per request, so nothing one shader does can touch another's result. More lets
  // one child (one make_backend, which is most of a child's cost) draw up to that many in
  // turn; a fault still costs only the request it hit, and the requests after it go to a
  // fresh child. What is given up: a request that corrupts the driver's state without
  // crashing can spoil the later ones in its child, and they share one address-space limit.
  std::size_t requests_per_child = 1;
};

enum class RunStatus {
  Ok,           // the draw returned a frame
  Failed,       // make_backend or the draw returned errors (a compile error, a missing input)
  Timeout,      // still running at the deadline; the child was killed
  Crashed,      // ended by a signal, a nonzero exit, or sent incomplete or garbled results
  OutOfMemory,  // an allocation failed under the address-space limit (see run_isolated)
  Unsupported,  // the context cannot compile the program's GLSL ES version
                // (kUnsupportedVersionRule)
};

// The rule of the draw's error when the context cannot compile the program's GLSL ES version
// (`#version 300 es` without GL_ARB_ES3_compatibility, OpenGL 4.3 or OpenGL ES 3.0): nothing
// was compiled, so the driver's log has nothing to say.
inline constexpr std::string_view kUnsupportedVersionRule = "backend-unsupported-version";

// "ok", "failed", "timeout", "crashed", "out-of-memory", "unsupported"
std::string_view to_string(RunStatus status);

struct IsolatedResult {
  RunStatus status = RunStatus::Crashed;
  std::optional<FrameResult> frame;  // exactly when Ok
  std::optional<BackendInfo> info;   // when the child got as far as making the backend
  // The child's diagnostics, plus for Timeout / Crashed / OutOfMemory one error explaining the
  // fault: rule "backend-timeout", "backend-crashed" (naming the signal, e.g. SIGSEGV), or
  // "backend-out-of-memory".
  Diagnostics diagnostics;
  // From the fork, or the previous result of the same child, to this result (or, for a fault,
  // to the reaping): the first request of a child carries its make_backend.
  double wall_ms = 0.0;
};

// Runs the requests in order in child processes (limits.requests_per_child apiece), each of
// which sets GALLIUM_DRIVER (llvmpipe and softpipe; Egl takes the environment as it is), makes
// the backend, draws and streams each result back as it is done. Returns one result per
// request, in order; a fault ends only the request it hit. Every child is reaped before this
// returns, and none is left running.
//
// Out-of-memory detection covers what the C++ runtime sees: a failed operator new (in LLVM,
// Mesa's C++ parts, this code) reaches a new-handler that reports it. Mesa's C code calls malloc
// and mmap directly; when those fail under the limit Mesa usually dereferences NULL or aborts,
// which is reported as Crashed (SIGSEGV, SIGABRT). A SIGKILL that the parent did not send,
// typically the kernel's OOM killer, is reported as Crashed and says so.
//
// Test hook: the children honour SHADECHECK_TEST_CHILD_FAULT=abort|segv|oom|truncate[:index]
// (truncate: send half a message, then exit 0), and in an AddressSanitizer build also
// heap-overflow (a one-byte heap overflow, which ASan reports). The fault comes after make_backend
// and before the draw, where Mesa compiles the shaders, in every request or only the index-th
// (0-based). It exists so the fault tests can provoke real faults without a crashing driver;
// nothing else sets it.
std::vector<IsolatedResult> run_isolated(BackendKind kind, const std::vector<DrawRequest>& requests,
                                         const IsolationLimits& limits = {});

// Environment variables a child sets, in order, after GALLIUM_DRIVER and before make_backend,
// so that they reach Mesa at its first context and touch no other process. The one this is for:
// GALLIUM_OVERRIDE_CPU_CAPS=sse4.1, which takes F16C (and AVX) from llvmpipe, so that it runs
// mediump in fp32 with 4-wide vectors (BackendInfo's canaries show which happened). A separate
// argument rather than a field of IsolationLimits, whose callers initialise it by position.
using ChildEnvironment = std::vector<std::pair<std::string, std::string>>;

std::vector<IsolatedResult> run_isolated(BackendKind kind, const std::vector<DrawRequest>& requests,
                                         const IsolationLimits& limits,
                                         const ChildEnvironment& environment);

// The same for requests[first, first + count) only, one result each, in order: how several
// callers share one request list (check --jobs), each child seeing the index it would have had
// in a run over the whole list (the test fault hook's index means the same either way).
std::vector<IsolatedResult> run_isolated_range(BackendKind kind,
                                               const std::vector<DrawRequest>& requests,
                                               std::size_t first, std::size_t count,
                                               const IsolationLimits& limits,
                                               const ChildEnvironment& environment = {});

}  // namespace shadecheck::runner
