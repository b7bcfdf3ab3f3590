// compile_and_link: a child process per batch of requests makes one OSMesa context per
// (profile, version) asked for, compiles and links (or draws) each request in it, and streams
// back one Info message (the context's version strings; for a draw, its whole BackendInfo) and
// one Result message (the driver's log, and an empty frame for "it linked", or the drawn frame)
// per request, in runner/frame_codec.h's wire format. The parent reads them under a deadline
// per request, as run_isolated does.
#include "runner/program_check.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "runner/gl/osmesa_api.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <map>
#include <new>
#include <thread>
#include <tuple>

#include "runner/frame_codec.h"
#include "runner/gl/gl_api.h"
#include "runner/gl/gl_backend.h"
#include "runner/gl/gl_program.h"
#include "runner/isolated_child.h"

namespace shadecheck::runner {

std::string_view to_string(GlProfile profile) {
  return profile == GlProfile::Core ? "core" : "compatibility";
}

namespace {

constexpr int kResultFd = 3;

bool write_all(int fd, const std::string& bytes) {
  const char* data = bytes.data();
  std::size_t size = bytes.size();
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void send(const std::string& message) {
  if (!write_all(kResultFd, message)) _exit(detail::kExitPipeLost);
}

// The new-handler: no allocation, the heap is exhausted.
[[noreturn]] void out_of_memory() {
  static const char marker[wire::kHeaderBytes] = {
      static_cast<char>(wire::MessageKind::OutOfMemory)};
  [[maybe_unused]] const ssize_t n = write(kResultFd, marker, sizeof marker);
  _exit(detail::kExitOutOfMemory);
}

// One OSMesa context per (profile, major, minor), made on first use and kept for the batch.
class Contexts {
 public:
  // Makes the context current; nullptr-free Api on success, with its strings in `info`.
  const gl::Api* current(const ProgramCheckRequest& r, BackendInfo& info, Diagnostics& diags) {
    const auto key = std::make_tuple(r.profile, r.major_version, r.minor_version);
    const OsmesaApi* osmesa = osmesa_api(diags);
    if (osmesa == nullptr) return nullptr;
    auto it = made_.find(key);
    if (it == made_.end()) {
      const int attributes[] = {
          OSMESA_FORMAT,
          OSMESA_RGBA,
          OSMESA_DEPTH_BITS,
          0,
          OSMESA_STENCIL_BITS,
          0,
          OSMESA_PROFILE,
          r.profile == GlProfile::Core ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE,
          OSMESA_CONTEXT_MAJOR_VERSION,
          r.major_version,
          OSMESA_CONTEXT_MINOR_VERSION,
          r.minor_version,
          0};
      Made made;
      made.context = osmesa->CreateContextAttribs(attributes, nullptr);
      it = made_.emplace(key, std::move(made)).first;
      if (it->second.context != nullptr &&
          osmesa->MakeCurrent(it->second.context, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
        it->second.missing = gl::load(
            it->second.api, [osmesa](const char* name) { return osmesa->GetProcAddress(name); });
      }
    }
    Made& made = it->second;
    const std::string asked = std::string(to_string(r.profile)) + " " +
                              std::to_string(r.major_version) + "." +
                              std::to_string(r.minor_version);
    if (made.context == nullptr ||
        !osmesa->MakeCurrent(made.context, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      diags.error("", 0, 0, "backend-context", "OSMesa could not make a " + asked + " context");
      return nullptr;
    }
    if (!made.missing.empty()) {
      diags.error("", 0, 0, "backend-context", "the " + asked + " context lacks " + made.missing);
      return nullptr;
    }
    const auto text = [&](GLenum name) {
      const auto* s = reinterpret_cast<const char*>(made.api.GetString(name));
      return std::string(s != nullptr ? s : "");
    };
    info.renderer = text(GL_RENDERER);
    info.version = text(GL_VERSION);
    info.vendor = text(GL_VENDOR);
    info.shading_language_version = text(GL_SHADING_LANGUAGE_VERSION);
    return &made.api;
  }

  // The whole BackendInfo of the current context (canaries included, a few tens of
  // milliseconds), measured at the first draw of each GLSL ES version in it and kept; its canary
  // warnings with it. `r` is a draw.
  const BackendInfo& measured(const ProgramCheckRequest& r, const gl::Api& api, BackendKind kind,
                              Diagnostics& canary_diags) {
    Made& made = made_.at(std::make_tuple(r.profile, r.major_version, r.minor_version));
    // Per GLSL ES version of the program drawn, which the canaries are written in.
    const int version = glsl_es_version_of(r.draw->vertex_source) == 300 ? 300 : 100;
    auto it = made.measured.find(version);
    if (it == made.measured.end())
      it = made.measured.emplace(version, gl::query_info(api, kind, version, canary_diags)).first;
    return it->second;
  }

 private:
  struct Made {
    OSMesaContext context =
        nullptr;  // never destroyed: the child _exits, which is faster and safer
    gl::Api api;
    std::string missing;
    std::map<int, BackendInfo> measured;  // by the canaries' GLSL ES version
  };
  std::map<std::tuple<GlProfile, int, int>, Made> made_;
  std::array<unsigned char, 4> buffer_{};  // 1x1 RGBA: never drawn into
};

// Compiles the given stages and links them when both are there.
bool check_program(const gl::Api& api, const ProgramCheckRequest& r, Diagnostics& diags) {
  gl::Objects objects(api);
  const GLuint program = objects.program();
  bool ok = true;
  for (const auto& [source, file, type] :
       {std::tuple{&r.vertex_source, &r.vertex_file, GLenum{GL_VERTEX_SHADER}},
        std::tuple{&r.fragment_source, &r.fragment_file, GLenum{GL_FRAGMENT_SHADER}}}) {
    if (source->empty()) continue;
    const GLuint shader = objects.shader(type);
    if (!gl::compile(api, shader, *source, *file, diags)) ok = false;
    api.AttachShader(program, shader);
  }
  if (!ok || r.vertex_source.empty() || r.fragment_source.empty()) return ok;
  std::string log;
  if (gl::link(api, program, log)) return true;
  gl::report_link_log(log, "backend-link", "driver: link: ", diags);
  return false;
}

// The child: everything between fork() and _exit().
[[noreturn]] void run_child(BackendKind kind, const std::vector<ProgramCheckRequest>& requests,
                            std::size_t first, std::size_t count, const IsolationLimits& limits,
                            int read_fd, int write_fd) {
  close(read_fd);
  if (write_fd != kResultFd && dup2(write_fd, kResultFd) < 0) _exit(detail::kExitSetupFailed);
  close_range(kResultFd + 1, ~0U, 0);  // the caller's other files are not the child's business
  const int null_fd = open("/dev/null", O_RDWR);
  if (null_fd >= 0) dup2(null_fd, STDOUT_FILENO);  // stderr stays: driver messages reach the user
  for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT, SIGTRAP, SIGSYS})
    std::signal(sig, SIG_DFL);
  std::signal(SIGPIPE, SIG_IGN);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  if (limits.address_space_bytes > 0) {
    const rlimit as{limits.address_space_bytes, limits.address_space_bytes};
    setrlimit(RLIMIT_AS, &as);
  }
  std::set_new_handler(out_of_memory);
  try {
    // Read by OSMesa at the first context, which this process has not made yet.
    setenv("GALLIUM_DRIVER", std::string(to_string(kind)).c_str(), 1);
    // These children compile one source in several contexts (profiles, versions). With Mesa's
    // disk shader cache, a source once compiled where it is valid is not compiled again where it
    // is not: glCompileShader succeeds from the cache, and the link then fails with "vertex
    // shader lacks `main'" (Mesa 22.3.6) instead of the compile error. Without the cache the
    // verdict and its message do not depend on what the machine compiled before.
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    Contexts contexts;
    for (std::size_t i = first; i < first + count; ++i) {
      BackendInfo info;
      info.kind = kind;
      Diagnostics diags;
      const gl::Api* api = contexts.current(requests[i], info, diags);
      if (requests[i].draw) {
        Diagnostics canary_diags;
        if (api != nullptr) info = contexts.measured(requests[i], *api, kind, canary_diags);
        send(wire::encode_info(info, canary_diags));
        std::optional<FrameResult> frame;
        if (api != nullptr) frame = gl::draw(*api, *requests[i].draw, diags);
        send(wire::encode_result(diags, frame));
        continue;
      }
      send(wire::encode_info(info, Diagnostics{}));
      const bool ok = api != nullptr && check_program(*api, requests[i], diags);
      send(wire::encode_result(diags,
                               ok ? std::optional<FrameResult>(FrameResult{}) : std::nullopt));
    }
  } catch (const std::bad_alloc&) {
    out_of_memory();
  } catch (...) {
    _exit(detail::kExitUncaught);
  }
  _exit(0);
}

using Clock = std::chrono::steady_clock;

// Forks one child for requests [first, first + count); returns between 1 and count results.
std::vector<ProgramCheckResult> run_batch(BackendKind kind,
                                          const std::vector<ProgramCheckRequest>& requests,
                                          std::size_t first, std::size_t count,
                                          const IsolationLimits& limits) {
  std::vector<ProgramCheckResult> results;
  const auto fault = [&](RunStatus status, const std::string& rule, const std::string& message) {
    ProgramCheckResult& r = results.emplace_back();
    r.status = status;
    r.diagnostics.error("", 0, 0, rule, message);
    return results;
  };
  int fds[2] = {-1, -1};
  if (pipe2(fds, O_CLOEXEC) != 0)
    return fault(RunStatus::Failed, "backend-isolation", "pipe2 failed");
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return fault(RunStatus::Failed, "backend-isolation",
                 std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    detail::die_with_parent(parent);  // a killed caller leaves no child running
    run_child(kind, requests, first, count, limits, fds[0], fds[1]);
  }
  close(fds[1]);

  const double timeout = std::clamp(limits.timeout_seconds, 0.0, 86400.0);
  const auto deadline_after = [&](Clock::time_point t) {
    return t + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout));
  };
  auto deadline = deadline_after(Clock::now());
  std::string buffer, garbled;
  std::optional<BackendInfo> info;
  Diagnostics info_diags;  // the canaries' warnings, which belong to the request they came with
  bool timed_out = false, out_of_memory_marker = false;
  std::string chunk(1 << 16, '\0');
  while (garbled.empty() && results.size() < count) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
    if (ready <= 0) continue;  // EINTR or the deadline, which the check above ends
    const ssize_t n = read(fds[0], chunk.data(), chunk.size());
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) break;
    buffer.append(chunk.data(), static_cast<std::size_t>(n));
    std::size_t at = 0;
    wire::Message m;
    while (garbled.empty() && wire::take_message(buffer, at, m, garbled) == wire::Take::Message) {
      if (m.kind == wire::MessageKind::OutOfMemory) {
        out_of_memory_marker = true;
      } else if (m.kind == wire::MessageKind::Info) {
        auto decoded = wire::decode_info(m.payload);
        if (!decoded)
          garbled = "its context-info message does not decode";
        else
          info = std::move(decoded->info), info_diags = std::move(decoded->diagnostics);
      } else if (auto decoded = wire::decode_result(m.payload)) {
        ProgramCheckResult& r = results.emplace_back();
        r.status = decoded->frame ? RunStatus::Ok : RunStatus::Failed;
        r.diagnostics = std::move(info_diags);
        r.diagnostics.append(decoded->diagnostics);
        if (info)
          std::tie(r.gl_version, r.glsl_version, r.renderer) =
              std::tie(info->version, info->shading_language_version, info->renderer);
        if (requests[first + results.size() - 1].draw) {
          r.frame = std::move(decoded->frame);
          r.info = info;
        }
        info.reset();
        info_diags = Diagnostics{};
        deadline = deadline_after(Clock::now());
      } else {
        garbled = "its result message does not decode";
      }
    }
    buffer.erase(0, at);
  }
  close(fds[0]);
  const bool finished = results.size() >= count;
  if (!finished) kill(pid, SIGKILL);  // a child that stopped short is not waited for
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (finished) return results;
  const std::string what = "the " + std::string(to_string(kind)) + " compile-and-link check";
  if (timed_out)
    return fault(RunStatus::Timeout, "backend-timeout",
                 what + " did not finish in time; its process was killed");
  if (out_of_memory_marker ||
      (WIFEXITED(status) && WEXITSTATUS(status) == detail::kExitOutOfMemory))
    return fault(RunStatus::OutOfMemory, "backend-out-of-memory",
                 what + " ran out of memory under its limit");
  if (!garbled.empty())
    return fault(RunStatus::Crashed, "backend-crashed", what + " sent garbled results: " + garbled);
  // Killed by us above only after EOF came early, so the status still says how the child ended.
  if (WIFSIGNALED(status) && WTERMSIG(status) != SIGKILL)
    return fault(RunStatus::Crashed, "backend-crashed",
                 what + "'s process was killed by signal " + std::to_string(WTERMSIG(status)));
  return fault(
      RunStatus::Crashed, "backend-crashed",
      what + "'s process ended without sending a result" +
          (WIFEXITED(status) ? " (exit status " + std::to_string(WEXITSTATUS(status)) + ")" : ""));
}

}  // namespace

std::vector<ProgramCheckResult> compile_and_link(BackendKind kind,
                                                 const std::vector<ProgramCheckRequest>& requests,
                                                 const IsolationLimits& limits) {
  std::vector<ProgramCheckResult> results;
  if (kind == BackendKind::Egl) {
    for (std::size_t i = 0; i < requests.size(); ++i) {
      ProgramCheckResult& r = results.emplace_back();
      r.status = RunStatus::Failed;
      r.diagnostics.error("", 0, 0, "backend-context",
                          "compile-and-link checks run on OSMesa (llvmpipe, softpipe) only");
    }
    return results;
  }
  const std::size_t per_child = std::max<std::size_t>(limits.requests_per_child, 1);
  while (results.size() < requests.size()) {
    const std::size_t first = results.size();
    for (auto& r :
         run_batch(kind, requests, first, std::min(per_child, requests.size() - first), limits))
      results.push_back(std::move(r));
  }
  return results;
}

}  // namespace shadecheck::runner
