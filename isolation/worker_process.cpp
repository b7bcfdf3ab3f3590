#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <vector>

#include "isolation/sanitizer.h"
#include "isolation/worker_protocol.h"

namespace shadecheck::isolation {

namespace {

// The worker's end: a batch arrives in one send, so one read brings several jobs.
class MessageReader {
 public:
  explicit MessageReader(int fd) : fd_(fd) {}

  // Blocks until a whole message has arrived; false at end of file or on an error.
  bool next(std::string& out) {
    while (!take_message(buffer_, used_, out)) {
      buffer_.erase(0, used_);
      used_ = 0;
      if (!read_some(fd_, buffer_)) return false;
    }
    return true;
  }

 private:
  int fd_;
  std::string buffer_;
  std::size_t used_ = 0;
};

// RLIMIT_CPU, renewed before each job to `seconds` past the CPU time used so far. The limit is in
// whole seconds, so most jobs find it where it is and need no system call to set it.
class CpuLimit {
 public:
  explicit CpuLimit(double seconds) : seconds_(seconds) { ::getrlimit(RLIMIT_CPU, &limit_); }

  void renew() {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    const double used = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                        static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
    rlim_t soft = static_cast<rlim_t>(std::ceil(used + seconds_));
    if (limit_.rlim_max != RLIM_INFINITY && soft > limit_.rlim_max) soft = limit_.rlim_max;
    if (soft == limit_.rlim_cur) return;
    limit_.rlim_cur = soft;
    ::setrlimit(RLIMIT_CPU, &limit_);
  }

 private:
  double seconds_;
  rlimit limit_{};
};

struct TestFault {
  std::string kind;  // segv, hang, oom
  std::string text;
};

TestFault read_test_fault() {
  const char* value = std::getenv("SHADECHECK_TEST_WORKER_FAULT");
  if (value == nullptr) return {};
  const std::string_view spec(value);
  const auto colon = spec.find(':');
  if (colon == std::string_view::npos) return {};
  return {std::string(spec.substr(0, colon)), std::string(spec.substr(colon + 1))};
}

void provoke(const std::string& kind) {
  if (kind == "segv") ::raise(SIGSEGV);
  if (kind == "hang") {
    volatile std::uint64_t spin = 0;
    for (;;) spin = spin + 1;
  }
  if (kind == "oom") {
    // Untouched blocks: the address-space limit is met at once, with no CPU spent filling pages.
    std::vector<std::unique_ptr<char[]>> hoard;
    for (;;) hoard.emplace_back(new char[std::size_t{64} << 20]);
  }
}

}  // namespace

[[noreturn]] void worker_main(int socket, pid_t parent, Progress& progress, const Work& work,
                              const WorkerLimits& limits) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(kExitPipeLost);
  if (limits.address_space_bytes > 0 && !kAddressSanitizerBuild) {
    const rlimit space{limits.address_space_bytes, limits.address_space_bytes};
    ::setrlimit(RLIMIT_AS, &space);
  }
  std::set_new_handler([] { ::_exit(kExitOutOfMemory); });
  const TestFault fault = read_test_fault();
  CpuLimit cpu_limit(limits.cpu_seconds);
  MessageReader reader(socket);
  std::string message;
  std::string results;  // the results not yet sent, as messages
  while (reader.next(message)) {
    if (message.size() < kJobWord) ::_exit(kExitPipeLost);
    std::uint64_t word = 0;
    std::memcpy(&word, message.data(), sizeof word);
    const std::string job = message.substr(kJobWord);
    progress.started.store(Clock::now().time_since_epoch().count(), std::memory_order_relaxed);
    progress.job.store(word >> 1, std::memory_order_release);
    cpu_limit.renew();
    if (!fault.kind.empty() && job.find(fault.text) != std::string::npos) provoke(fault.kind);
    try {
      append_message(results, work(job));
    } catch (const std::bad_alloc&) {
      ::_exit(kExitOutOfMemory);
    } catch (...) {
      ::_exit(kExitUncaught);
    }
    progress.job.store(Progress::kBetweenJobs, std::memory_order_release);
    if ((word & 1) != 0 || results.size() >= kResultBytesHeld) {
      if (!write_all(socket, results)) ::_exit(kExitPipeLost);
      results.clear();
    }
  }
  ::_exit(0);
}

}  // namespace shadecheck::isolation
