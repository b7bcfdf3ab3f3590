#include "isolation/worker_pool.h"

#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <iterator>
#include <map>
#include <memory>
#include <new>
#include <vector>

#include <fmt/format.h>

#include "isolation/sanitizer.h"

namespace shadecheck::isolation {

namespace {

using Clock = std::chrono::steady_clock;

// Exit statuses a worker uses on purpose, clear of the shell's 126..165.
constexpr int kExitOutOfMemory = 97;
constexpr int kExitUncaught = 99;
constexpr int kExitPipeLost = 100;

// ---- Messages: an 8-byte length, then the bytes ---------------------------------------------

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    // MSG_NOSIGNAL: a peer that died gives EPIPE here rather than a SIGPIPE for the process.
    const ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool send_message(int fd, std::string_view bytes) {
  // The length and the bytes in one send: one system call a message, not two.
  const std::uint64_t size = bytes.size();
  std::string message(sizeof size + bytes.size(), '\0');
  std::memcpy(message.data(), &size, sizeof size);
  std::memcpy(message.data() + sizeof size, bytes.data(), bytes.size());
  return write_all(fd, message.data(), message.size());
}

// Takes the message that starts at buffer[used] into `out` and advances `used` past it; false
// while the buffer holds only part of it.
bool take_message(const std::string& buffer, std::size_t& used, std::string& out) {
  std::uint64_t size = 0;
  if (buffer.size() - used < sizeof size) return false;
  std::memcpy(&size, buffer.data() + used, sizeof size);
  if (buffer.size() - used - sizeof size < size) return false;
  out.assign(buffer, used + sizeof size, size);
  used += sizeof size + size;
  return true;
}

// Appends what one read(2) gives to `buffer`; false at end of file or on an error.
bool read_some(int fd, std::string& buffer) {
  char chunk[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buffer.append(chunk, static_cast<std::size_t>(n));
    return true;
  }
}

// The worker's end: the caller sends a job or two ahead, so one read often brings more than one.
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

// ---- The worker side -----------------------------------------------------------------------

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

[[noreturn]] void worker_main(int socket, pid_t parent, const Work& work,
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
  std::string job;
  while (reader.next(job)) {
    cpu_limit.renew();
    if (!fault.kind.empty() && job.find(fault.text) != std::string::npos) provoke(fault.kind);
    std::string result;
    try {
      result = work(job);
    } catch (const std::bad_alloc&) {
      ::_exit(kExitOutOfMemory);
    } catch (...) {
      ::_exit(kExitUncaught);
    }
    if (!send_message(socket, result)) ::_exit(kExitPipeLost);
  }
  ::_exit(0);
}

// ---- The caller's side ---------------------------------------------------------------------

struct Worker {
  pid_t pid = -1;
  int socket = -1;
  // The jobs sent to it, in order; the first is the one it is doing. More than one is sent so
  // that a worker finds its next job waiting when it finishes one, instead of sleeping until the
  // caller has read the result and answered.
  std::deque<std::uint64_t> queue;
  Clock::time_point deadline;  // wall clock, of the first job in the queue
  std::string received;        // the bytes of results not yet read whole
};

class Pool {
 public:
  Pool(const Work& work, const WorkerLimits& limits) : work_(work), limits_(limits) {}

  ~Pool() {
    for (Worker& w : workers_) retire(w, false);
  }

  void run(const NextJob& next, const Deliver& deliver) {
    workers_.resize(std::max<std::size_t>(1, limits_.workers));
    bool exhausted = false;
    while (true) {
      hand_out_jobs(next, exhausted);
      for (auto it = outcomes_.find(delivered_); it != outcomes_.end();
           it = outcomes_.find(delivered_)) {
        auto job = jobs_.extract(delivered_);
        JobOutcome outcome = std::move(it->second);
        outcomes_.erase(it);
        ++delivered_;
        deliver(job.mapped(), std::move(outcome));
      }
      if (exhausted && requeued_.empty() && delivered_ == produced_) return;
      wait_for_results();
    }
  }

 private:
  static constexpr std::size_t kQueueDepth = 2;

  // Fills the workers' queues, the shortest first, from the jobs a dead worker left and then
  // from next(), while the reorder window allows.
  void hand_out_jobs(const NextJob& next, bool& exhausted) {
    while (true) {
      Worker* shortest = nullptr;
      for (Worker& w : workers_) {
        if (w.queue.size() < kQueueDepth &&
            (shortest == nullptr || w.queue.size() < shortest->queue.size()))
          shortest = &w;
      }
      if (shortest == nullptr) return;
      if (!requeued_.empty()) {
        const std::uint64_t seq = requeued_.front();
        requeued_.pop_front();
        send(*shortest, seq);
        continue;
      }
      if (exhausted || produced_ - delivered_ >= std::max<std::size_t>(1, limits_.reorder_window))
        return;
      auto job = next();
      if (!job) {
        exhausted = true;
        return;
      }
      jobs_.emplace(produced_, std::move(*job));
      send(*shortest, produced_++);
    }
  }

  void spawn(Worker& w) {
    int sockets[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) {
      throw std::runtime_error(
          fmt::format("cannot make a worker's socket: {}", std::strerror(errno)));
    }
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(sockets[0]);
      ::close(sockets[1]);
      throw std::runtime_error(
          fmt::format("cannot start a worker process: {}", std::strerror(errno)));
    }
    if (pid == 0) {
      ::close(sockets[0]);
      for (const Worker& other : workers_) {
        if (other.socket >= 0) ::close(other.socket);
      }
      worker_main(sockets[1], parent, work_, limits_);
    }
    ::close(sockets[1]);
    w = Worker{};
    w.pid = pid;
    w.socket = sockets[0];
  }

  void start_clock(Worker& w) {
    w.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(limits_.wall_seconds));
  }

  // Sends job `seq` to `w`, starting a worker there first if none runs. A worker found dead when
  // a job is sent is handled as if it had died doing its first job.
  void send(Worker& w, std::uint64_t seq) {
    if (w.pid < 0) spawn(w);
    if (!send_message(w.socket, jobs_.at(seq))) {
      if (w.queue.empty()) {
        // It had nothing to do, so it was not the job that killed it: try a fresh one once.
        retire(w, true);
        spawn(w);
        if (send_message(w.socket, jobs_.at(seq))) {
          w.queue.push_back(seq);
          start_clock(w);
          return;
        }
        retire(w, true);
        outcomes_[seq] = JobOutcome{JobStatus::Crashed, {}, 0, kExitPipeLost, 0.0};
        return;
      }
      requeued_.push_front(seq);
      lose(w, false);
      return;
    }
    if (w.queue.empty()) start_clock(w);
    w.queue.push_back(seq);
  }

  // Closes the worker's socket and reaps it (killing it first when `kill_first`); returns its
  // wait status.
  int retire(Worker& w, bool kill_first) {
    int status = 0;
    if (w.pid < 0) return status;
    if (kill_first) ::kill(w.pid, SIGKILL);
    ::close(w.socket);
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    w = Worker{};
    return status;
  }

  JobOutcome classify(int status, bool killed_for_time) const {
    JobOutcome outcome;
    if (killed_for_time) {
      outcome.status = JobStatus::Timeout;
      outcome.limit_seconds = limits_.wall_seconds;
    } else if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU) {
      outcome.status = JobStatus::Timeout;
      outcome.limit_seconds = limits_.cpu_seconds;
    } else if (WIFSIGNALED(status)) {
      outcome.signal = WTERMSIG(status);
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == kExitOutOfMemory) {
      outcome.status = JobStatus::OutOfMemory;
    } else if (WIFEXITED(status)) {
      outcome.exit_status = WEXITSTATUS(status);
    }
    return outcome;
  }

  // The worker died, or was killed, doing the first job of its queue: that job gets the fault,
  // and the jobs queued behind it go to other workers.
  void lose(Worker& w, bool killed_for_time) {
    std::deque<std::uint64_t> queue = std::move(w.queue);
    const int status = retire(w, killed_for_time);
    if (queue.empty()) return;
    outcomes_[queue.front()] = classify(status, killed_for_time);
    requeued_.insert(requeued_.begin(), std::next(queue.begin()), queue.end());
  }

  // Reads what the busy workers send until at least one job ends or a deadline passes.
  void wait_for_results() {
    std::vector<pollfd> fds;
    std::vector<Worker*> owners;
    Clock::time_point earliest = Clock::time_point::max();
    for (Worker& w : workers_) {
      if (w.queue.empty()) continue;
      fds.push_back({w.socket, POLLIN, 0});
      owners.push_back(&w);
      earliest = std::min(earliest, w.deadline);
    }
    if (fds.empty()) return;
    const auto wait =
        std::chrono::duration_cast<std::chrono::milliseconds>(earliest - Clock::now()).count();
    const int timeout_ms = static_cast<int>(std::clamp<long long>(wait + 1, 0, 60'000));
    if (::poll(fds.data(), fds.size(), timeout_ms) < 0 && errno != EINTR) {
      throw std::runtime_error(fmt::format("poll on the workers failed: {}", std::strerror(errno)));
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) != 0) read_from(*owners[i]);
    }
    const auto now = Clock::now();
    for (Worker& w : workers_) {
      if (!w.queue.empty() && now >= w.deadline) lose(w, true);
    }
  }

  void read_from(Worker& w) {
    if (!read_some(w.socket, w.received)) {
      lose(w, false);
      return;
    }
    std::size_t used = 0;
    std::string payload;
    while (!w.queue.empty() && take_message(w.received, used, payload)) {
      JobOutcome outcome;
      outcome.status = JobStatus::Ok;
      outcome.payload = std::move(payload);
      outcomes_[w.queue.front()] = std::move(outcome);
      w.queue.pop_front();
      start_clock(w);
    }
    w.received.erase(0, used);
  }

  const Work& work_;
  const WorkerLimits& limits_;
  std::vector<Worker> workers_;
  std::map<std::uint64_t, std::string> jobs_;
  std::map<std::uint64_t, JobOutcome> outcomes_;
  std::deque<std::uint64_t> requeued_;  // jobs a dead worker had queued but not started
  std::uint64_t produced_ = 0;
  std::uint64_t delivered_ = 0;
};

}  // namespace

std::size_t available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<std::size_t>(n) : 1;
}

void run_jobs(const NextJob& next, const Work& work, const Deliver& deliver,
              const WorkerLimits& limits) {
  Pool pool(work, limits);
  pool.run(next, deliver);
}

std::string describe_signal(int signal) {
  const char* abbrev = ::sigabbrev_np(signal);
  return abbrev != nullptr ? fmt::format("signal {}, SIG{}", signal, abbrev)
                           : fmt::format("signal {}", signal);
}

}  // namespace shadecheck::isolation
