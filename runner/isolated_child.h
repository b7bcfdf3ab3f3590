// The child side of run_isolated (runner/isolated_run.h): everything between fork() and
// _exit(). Private to runner/.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <vector>

#include "runner/backend.h"
#include "runner/draw_request.h"
#include "runner/isolated_run.h"

namespace shadecheck::runner::detail {

// Exit codes the parent reads: a distinct status per way the child can stop on purpose, so
// none is mistaken for a driver's exit(1). Chosen clear of the shell's 126..165 range.
constexpr int kExitOutOfMemory = 97;  // operator new failed; the OutOfMemory marker was sent
constexpr int kExitSetupFailed = 98;  // could not arrange its file descriptors
constexpr int kExitUncaught = 99;     // an exception other than std::bad_alloc escaped
constexpr int kExitPipeLost = 100;    // the parent stopped reading before the results were sent

// The first thing a child does: asks the kernel to SIGKILL it when its parent dies, so that a
// parent killed outright (SIGKILL, a crash, a CI runner stopping the job) leaves no child drawing
// an endless shader for ever, and exits at once when `parent` (the caller's getpid() before the
// fork) already died before it could ask.
void die_with_parent(pid_t parent);

// Makes the backend, draws requests[first, first + count) in order and sends each result on
// write_fd as it is done; never returns. read_fd is the parent's end, closed first.
[[noreturn]] void run_child(BackendKind kind, const std::vector<DrawRequest>& requests,
                            std::size_t first, std::size_t count, const IsolationLimits& limits,
                            const ChildEnvironment& environment, int read_fd, int write_fd);

}  // namespace shadecheck::runner::detail
