#include "runner/isolated_child.h"

#include <dirent.h>
#include <fcntl.h>
#include <malloc.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "runner/frame_codec.h"

namespace shadecheck::runner::detail {

namespace {

constexpr int kResultFd = 3;  // where the result pipe lives in the child, whatever it was

int g_result_fd = -1;

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;  // EPIPE: the parent gave up on us (SIGPIPE is ignored, so we get to exit)
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void send(const std::string& message) {
  if (!write_all(g_result_fd, message.data(), message.size())) _exit(kExitPipeLost);
}

// The new-handler. Allocation-free and async-signal-safe on purpose: the heap is exhausted.
[[noreturn]] void report_out_of_memory() {
  static const char marker[wire::kHeaderBytes] = {
      static_cast<char>(wire::MessageKind::OutOfMemory)};
  write_all(g_result_fd, marker, sizeof marker);
  _exit(kExitOutOfMemory);
}

// Closes every descriptor above kResultFd. close_range needs Linux 5.9; older kernels answer
// ENOSYS and get the /proc/self/fd walk instead.
void close_from(int first) {
  if (close_range(static_cast<unsigned>(first), ~0U, 0) == 0) return;
  std::vector<int> open;
  if (DIR* dir = opendir("/proc/self/fd")) {
    while (const dirent* entry = readdir(dir))
      if (entry->d_name[0] != '.') open.push_back(std::atoi(entry->d_name));
    closedir(dir);  // closes the DIR's own descriptor before the loop below could
  }
  for (int fd : open)
    if (fd >= first) close(fd);
}

// The child keeps only the result pipe and stderr (so driver messages still reach the user).
// Anything else inherited (the caller's files and sockets, other pipes) is closed: a child
// must not hold the caller's resources open or write into them. stdin and stdout point at
// /dev/null rather than being closed, so no later open() can land on fd 0 or 1 and receive a
// stray printf.
void keep_only_result_pipe(int read_fd, int write_fd) {
  close(read_fd);
  if (write_fd != kResultFd && dup2(write_fd, kResultFd) < 0) _exit(kExitSetupFailed);
  close_from(kResultFd + 1);
  const int null_fd = open("/dev/null", O_RDWR);
  if (null_fd < 0) _exit(kExitSetupFailed);
  dup2(null_fd, STDIN_FILENO);
  dup2(null_fd, STDOUT_FILENO);
  if (null_fd > STDERR_FILENO && null_fd != kResultFd) close(null_fd);
  g_result_fd = kResultFd;
}

// A caller's crash reporter or signal mask must not swallow the child's faults: the parent
// learns of a crash only from the signal that ended the child.
void restore_default_signals() {
  for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT, SIGTRAP, SIGSYS})
    std::signal(sig, SIG_DFL);
  std::signal(SIGPIPE, SIG_IGN);  // a parent that gave up reading shows as EPIPE, handled in send
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
}

// glibc raises its mmap threshold each time a large mmapped block is freed, and a fork
// inherits the raised value: a caller that has handled a few frames hands its children a
// malloc that serves big blocks from the heap, which must clear them, instead of from fresh
// zero pages. Measured: softpipe's make_backend takes twice as long (430 ms instead of 240).
// Pinning the threshold at glibc's initial 128 KiB gives every child a fresh process's malloc.
void reset_malloc_tuning() { mallopt(M_MMAP_THRESHOLD, 128 * 1024); }

void apply_limits(const IsolationLimits& limits) {
  const rlimit no_core{0, 0};  // a crashing shader must not litter the disk with core files
  setrlimit(RLIMIT_CORE, &no_core);
  if (limits.address_space_bytes > 0) {
    const rlimit as{limits.address_space_bytes, limits.address_space_bytes};
    setrlimit(RLIMIT_AS, &as);
  }
}

char* volatile g_hoard = nullptr;  // volatile, so the test allocations are not optimised away

// SHADECHECK_TEST_CHILD_FAULT=abort|segv|oom|truncate|heap-overflow[:index]: see run_isolated in
// isolated_run.h (heap-overflow only in an AddressSanitizer build).
void inject_test_fault(std::size_t index) {
  const char* spec = std::getenv("SHADECHECK_TEST_CHILD_FAULT");
  if (spec == nullptr) return;
  const std::string_view text(spec);
  const std::size_t colon = text.find(':');
  if (colon != std::string_view::npos && text.substr(colon + 1) != std::to_string(index)) return;
  const std::string_view fault = text.substr(0, colon);
  if (fault == "abort") std::abort();
  if (fault == "segv") {
    // A store to a page mapped without access: a real segmentation fault, which UBSan does not
    // turn into a "store to null pointer" report first (as it would a null store in the asan
    // preset), and which the compiler cannot fold into a trap (SIGILL).
    void* page = mmap(nullptr, 4096, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (page != MAP_FAILED) {
      int* volatile target = static_cast<int*>(page);
      *target = 1;
    }
    std::raise(SIGSEGV);  // no mapping to be had: the same signal all the same
  }
  if constexpr (kAddressSanitizerBuild) {
    if (fault == "heap-overflow") {  // a memory error in the child: ASan reports it and exits 1
      char* volatile block = new char[16];
      block[16] = 1;
      delete[] block;
    }
  }
  if (fault == "truncate") {  // half a message, then a clean exit: what a torn write looks like
    const std::string message = wire::encode_result(Diagnostics{}, std::nullopt);
    write_all(g_result_fd, message.data(), message.size() / 2);
    _exit(0);
  }
  if (fault == "oom") {
    // Untouched blocks cost address space, not memory, so this is quick and harmless. Without
    // a limit it would run until the kernel refuses mappings; give it one.
    rlimit as{};
    if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur == RLIM_INFINITY) {
      as.rlim_cur = 1ull << 30;
      setrlimit(RLIMIT_AS, &as);
    }
    for (;;) g_hoard = new char[256u << 20];
  }
}

}  // namespace

void die_with_parent(pid_t parent) {
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(kExitSetupFailed);
}

void run_child(BackendKind kind, const std::vector<DrawRequest>& requests, std::size_t first,
               std::size_t count, const IsolationLimits& limits,
               const ChildEnvironment& environment, int read_fd, int write_fd) {
  reset_malloc_tuning();
  restore_default_signals();
  keep_only_result_pipe(read_fd, write_fd);
  apply_limits(limits);
  std::set_new_handler(report_out_of_memory);
  try {
    // OSMesa reads it at the first context; only this child's environment changes.
    if (kind != BackendKind::Egl) setenv("GALLIUM_DRIVER", std::string(to_string(kind)).c_str(), 1);
    for (const auto& [name, value] : environment) setenv(name.c_str(), value.c_str(), 1);
    Diagnostics made;
    // The canaries are measured in the GLSL ES version of the programs drawn, which run_isolated
    // gives one child alone.
    const auto backend =
        make_backend(kind, made, glsl_es_version_of(requests[first].vertex_source));
    if (backend == nullptr) {  // the same failure answers every request
      const std::string failed = wire::encode_result(made, std::nullopt);
      for (std::size_t i = 0; i < count; ++i) send(failed);
      _exit(0);
    }
    send(wire::encode_info(backend->info(), made));  // first, so a crash in a draw keeps it
    for (std::size_t i = first; i < first + count; ++i) {
      inject_test_fault(i);
      Diagnostics drawn;
      const auto frame = backend->draw(requests[i], drawn);
      send(wire::encode_result(drawn, frame));
    }
  } catch (const std::bad_alloc&) {
    report_out_of_memory();  // a new-handler replaced by a library, or a bad_alloc thrown by hand
  } catch (...) {
    _exit(kExitUncaught);
  }
  // _exit, not exit: no atexit handlers, no stdio flush of buffers copied from the caller, and
  // no teardown of the GL context, which is the slow and crash-prone part.
  _exit(0);
}

}  // namespace shadecheck::runner::detail
