// The parent side of run_isolated: fork, read the child's stream under a deadline, reap, and
// turn how the child ended into a RunStatus. The child side is runner/isolated_child.cpp.
#include "runner/isolated_run.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <sstream>
#include <string>
#include <thread>

#include "runner/frame_codec.h"
#include "runner/isolated_child.h"

namespace shadecheck::runner {

std::string_view to_string(RunStatus status) {
  switch (status) {
    case RunStatus::Ok:
      return "ok";
    case RunStatus::Failed:
      return "failed";
    case RunStatus::Timeout:
      return "timeout";
    case RunStatus::Crashed:
      return "crashed";
    case RunStatus::OutOfMemory:
      return "out-of-memory";
    case RunStatus::Unsupported:
      return "unsupported";
  }
  return "crashed";
}

namespace {

// The draw's refusal of a GLSL ES version its context cannot compile (runner/gl/gl_draw.cpp).
bool unsupported(const Diagnostics& diagnostics) {
  for (const Diagnostic& d : diagnostics.items())
    if (d.severity == Severity::Error && d.rule == kUnsupportedVersionRule) return true;
  return false;
}

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

// One child's run over requests [first, first + count): what it has sent so far, decoded as it
// arrives (each result restarts the clock for the next request), and how it ended.
class ChildRun {
 public:
  ChildRun(BackendKind kind, const IsolationLimits& limits, const DrawRequest* requests,
           std::size_t count, Clock::time_point forked)
      : kind_(kind),
        limits_(limits),
        requests_(requests),
        count_(count),
        last_(forked),
        deadline_(deadline_after(forked)) {}

  // Reads until end of file or a deadline, then reaps `pid`. End of file is not the exit (a
  // child could close the pipe and carry on), so the exit is awaited under the same deadline.
  void collect(pid_t pid, int fd);

  // The results received, then, if the child stopped short of `count`, one for the request it
  // stopped at: Timeout, Crashed or OutOfMemory.
  std::vector<IsolatedResult> results(std::size_t count);

 private:
  // The limit of the request now running: its own, else the limits'.
  double timeout_seconds() const {
    const double own = done_.size() < count_ ? requests_[done_.size()].timeout_seconds : 0.0;
    return own > 0.0 ? own : limits_.timeout_seconds;
  }
  Clock::time_point deadline_after(Clock::time_point t) const {
    // Huge timeouts would overflow the clock's arithmetic; a day is "no timeout" in practice.
    const double timeout = std::clamp(timeout_seconds(), 0.0, 86400.0);
    return t + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout));
  }
  std::string timeout_note() const {
    const std::string note =
        done_.size() < count_ ? requests_[done_.size()].timeout_note : std::string();
    return note.empty() ? note : " (" + note + ")";
  }
  void consume();  // decodes the complete messages at the front of buffer_
  void kill_and_reap(pid_t pid);

  BackendKind kind_;
  const IsolationLimits& limits_;
  const DrawRequest* requests_;  // the child's first request; done_.size() indexes the running one
  std::size_t count_;            // the child's requests
  std::string buffer_;           // bytes received and not yet decoded
  std::optional<BackendInfo> info_;
  Diagnostics backend_diagnostics_;  // make_backend's, given to every result of this child
  std::vector<IsolatedResult> done_;
  Clock::time_point last_;      // the fork or the latest result
  Clock::time_point deadline_;  // for the request now running
  bool out_of_memory_marker_ = false;
  std::string garbled_;     // why the stream cannot be read further
  std::string read_error_;  // poll or read failed on our side
  bool timed_out_ = false;
  bool killed_ = false;  // by us, so a SIGKILL status says nothing about the child
  int wait_status_ = 0;
};

void ChildRun::kill_and_reap(pid_t pid) {
  killed_ = true;
  kill(pid, SIGKILL);
  while (waitpid(pid, &wait_status_, 0) < 0 && errno == EINTR) {
  }
}

void ChildRun::consume() {
  std::size_t at = 0;
  wire::Message m;
  while (garbled_.empty() && wire::take_message(buffer_, at, m, garbled_) == wire::Take::Message) {
    if (m.kind == wire::MessageKind::OutOfMemory) {
      out_of_memory_marker_ = true;
    } else if (m.kind == wire::MessageKind::Info) {
      if (auto decoded = wire::decode_info(m.payload)) {
        info_ = std::move(decoded->info);
        backend_diagnostics_ = std::move(decoded->diagnostics);
      } else {
        garbled_ = "its backend-info message does not decode";
      }
    } else if (auto decoded = wire::decode_result(m.payload)) {
      IsolatedResult& r = done_.emplace_back();
      r.status = decoded->frame                      ? RunStatus::Ok
                 : unsupported(decoded->diagnostics) ? RunStatus::Unsupported
                                                     : RunStatus::Failed;
      r.frame = std::move(decoded->frame);
      r.info = info_;
      r.diagnostics = backend_diagnostics_;
      r.diagnostics.append(decoded->diagnostics);
      const auto now = Clock::now();
      r.wall_ms = ms_between(last_, now);
      last_ = now;
      deadline_ = deadline_after(now);
    } else {
      garbled_ = "its result message does not decode";
    }
  }
  buffer_.erase(0, at);
}

void ChildRun::collect(pid_t pid, int fd) {
  constexpr std::size_t kChunk = 1 << 20;
  // A bigger pipe (Linux allows 1 MiB unprivileged) lets a frame cross in fewer wake-ups.
  fcntl(fd, F_SETPIPE_SZ, static_cast<int>(kChunk));
  std::string chunk(kChunk, '\0');
  for (;;) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline_ - Clock::now()).count();
    if (left <= 0) {
      timed_out_ = true;
      return kill_and_reap(pid);
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) {
      read_error_ = std::string("poll failed: ") + std::strerror(errno);
      return kill_and_reap(pid);
    }
    if (ready == 0) continue;  // the deadline check above ends it
    const ssize_t n = read(fd, chunk.data(), chunk.size());
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      read_error_ = std::string("read failed: ") + std::strerror(errno);
      return kill_and_reap(pid);
    }
    buffer_.append(chunk.data(), static_cast<std::size_t>(n));
    consume();
    if (!garbled_.empty()) return kill_and_reap(pid);  // nothing after garbage can be trusted
  }
  if (!buffer_.empty() && garbled_.empty()) garbled_ = "the stream ends inside a message";
  for (;;) {
    const pid_t reaped = waitpid(pid, &wait_status_, WNOHANG);
    if (reaped == pid) return;
    if (reaped < 0 && errno == ECHILD) {
      // The caller set SIGCHLD to SIG_IGN, so the kernel reaped it and its status is lost;
      // judge by the stream alone.
      wait_status_ = 0;
      return;
    }
    if (Clock::now() >= deadline_) {
      timed_out_ = true;
      return kill_and_reap(pid);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // the exit follows EOF at once
  }
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGSEGV:
      return "SIGSEGV (segmentation fault)";
    case SIGABRT:
      return "SIGABRT (abort)";
    case SIGBUS:
      return "SIGBUS (bus error)";
    case SIGFPE:
      return "SIGFPE (arithmetic exception)";
    case SIGILL:
      return "SIGILL (illegal instruction)";
    case SIGTRAP:
      return "SIGTRAP (trap)";
    case SIGSYS:
      return "SIGSYS (bad system call)";
    case SIGKILL:
      return "SIGKILL";
    case SIGTERM:
      return "SIGTERM";
    case SIGXCPU:
      return "SIGXCPU (CPU time limit)";
    default:
      return "signal " + std::to_string(sig);
  }
}

std::string exit_reason(int code) {
  switch (code) {
    case detail::kExitSetupFailed:
      return " (it could not set up its file descriptors)";
    case detail::kExitUncaught:
      return " (an unexpected C++ exception)";
    case detail::kExitPipeLost:
      return " (it could not send its results)";
    // AddressSanitizer and UndefinedBehaviorSanitizer end a process with status 1 after their
    // report, which the child wrote to its stderr (the caller's): say where to look.
    case 1:
      return kAddressSanitizerBuild
                 ? " (in this sanitizer build: see the sanitizer's report on stderr)"
                 : "";
    default:
      return "";
  }
}

std::string seconds(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

std::vector<IsolatedResult> ChildRun::results(std::size_t count) {
  const std::string limit =
      seconds(timeout_seconds()) + timeout_note();  // of the request it stopped at
  std::vector<IsolatedResult> out = std::move(done_);
  if (out.size() >= count) {
    out.resize(count);
    return out;
  }
  IsolatedResult& r = out.emplace_back();
  r.info = info_;
  r.diagnostics = backend_diagnostics_;
  r.wall_ms = ms_between(last_, Clock::now());
  const std::string what = "the " + std::string(to_string(kind_)) + " draw";
  const auto fault = [&](RunStatus status, const char* rule, const std::string& message) {
    r.status = status;
    r.diagnostics.error("", 0, 0, rule, message);
    return out;
  };
  const int status = wait_status_;
  if (timed_out_)
    return fault(RunStatus::Timeout, "backend-timeout",
                 what + " did not finish within " + limit + "; its process was killed");
  if (!read_error_.empty())
    return fault(RunStatus::Crashed, "backend-crashed",
                 "reading the results of " + what + ": " + read_error_);
  if (out_of_memory_marker_ ||
      (WIFEXITED(status) && WEXITSTATUS(status) == detail::kExitOutOfMemory))
    return fault(RunStatus::OutOfMemory, "backend-out-of-memory",
                 what + " ran out of memory under its address-space limit of " +
                     std::to_string(limits_.address_space_bytes >> 20) +
                     " MiB; its process was stopped");
  if (WIFSIGNALED(status) && !killed_) {
    const int sig = WTERMSIG(status);
    return fault(
        RunStatus::Crashed, "backend-crashed",
        what + "'s process was killed by " + signal_name(sig) +
            (sig == SIGKILL
                 ? ", not by shadecheck; the kernel's out-of-memory killer is the usual sender"
                 : ""));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return fault(RunStatus::Crashed, "backend-crashed",
                 what + "'s process exited with status " + std::to_string(WEXITSTATUS(status)) +
                     exit_reason(WEXITSTATUS(status)));
  return fault(
      RunStatus::Crashed, "backend-crashed",
      what + "'s process sent incomplete or garbled results: " +
          (garbled_.empty() ? std::string("it exited without sending a result") : garbled_));
}

// Forks one child for requests [first, first + count); returns between 1 and count results.
std::vector<IsolatedResult> run_child(BackendKind kind, const std::vector<DrawRequest>& requests,
                                      std::size_t first, std::size_t count,
                                      const IsolationLimits& limits,
                                      const ChildEnvironment& environment) {
  const auto failed = [&](const char* call) {
    IsolatedResult r;
    r.status = RunStatus::Failed;
    r.diagnostics.error("", 0, 0, "backend-isolation",
                        std::string(call) + " failed: " + std::strerror(errno));
    return std::vector<IsolatedResult>{std::move(r)};
  };
  int fds[2] = {-1, -1};
  // Close-on-exec is irrelevant to our own child (no exec) but keeps the pipe out of any
  // program the caller starts meanwhile, which would hold its end open and delay EOF.
  if (pipe2(fds, O_CLOEXEC) != 0) return failed("pipe2");
  const auto forked = Clock::now();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    auto out = failed("fork");
    close(fds[0]);
    close(fds[1]);
    return out;
  }
  if (pid == 0) {
    detail::die_with_parent(parent);  // a killed caller leaves no child running
    detail::run_child(kind, requests, first, count, limits, environment, fds[0], fds[1]);
  }
  close(fds[1]);  // else our own copy of the write end would keep EOF from ever arriving
  ChildRun run(kind, limits, requests.data() + first, count, forked);
  run.collect(pid, fds[0]);
  close(fds[0]);
  return run.results(count);
}

}  // namespace

std::vector<IsolatedResult> run_isolated(BackendKind kind, const std::vector<DrawRequest>& requests,
                                         const IsolationLimits& limits) {
  return run_isolated(kind, requests, limits, ChildEnvironment{});
}

std::vector<IsolatedResult> run_isolated(BackendKind kind, const std::vector<DrawRequest>& requests,
                                         const IsolationLimits& limits,
                                         const ChildEnvironment& environment) {
  return run_isolated_range(kind, requests, 0, requests.size(), limits, environment);
}

std::vector<IsolatedResult> run_isolated_range(BackendKind kind,
                                               const std::vector<DrawRequest>& requests,
                                               std::size_t first, std::size_t count,
                                               const IsolationLimits& limits,
                                               const ChildEnvironment& environment) {
  const std::size_t per_child = std::max<std::size_t>(limits.requests_per_child, 1);
  const std::size_t end =
      first + std::min(count, requests.size() - std::min(first, requests.size()));
  std::vector<IsolatedResult> results;
  results.reserve(end - std::min(first, end));
  while (first + results.size() < end) {
    const std::size_t next = first + results.size();
    // A child measures its canaries in one GLSL ES version, so its requests share it.
    std::size_t count_here = 1;
    const int version = glsl_es_version_of(requests[next].vertex_source);
    while (count_here < std::min(per_child, end - next) &&
           glsl_es_version_of(requests[next + count_here].vertex_source) == version)
      ++count_here;
    for (IsolatedResult& r : run_child(kind, requests, next, count_here, limits, environment))
      results.push_back(std::move(r));
  }
  return results;
}

}  // namespace shadecheck::runner
