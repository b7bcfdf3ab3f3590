#include "isolation/worker_pool.h"

#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <deque>
#include <map>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "isolation/worker_protocol.h"

namespace shadecheck::isolation {

namespace {

// Jobs go to a worker in batches, and it sends the results of a batch in one message: with a
// message each way for every job, the caller was woken for every job, and the batches halve its
// CPU time (docs/limits.md). A batch is sized to take about kBatchTime, so that the caller is
// woken about a hundred times a second for each worker whatever the jobs cost, and jobs that
// take longer than that go one at a time.
constexpr auto kBatchTime = std::chrono::milliseconds(10);
constexpr std::size_t kMaxBatch = 32;
// Batches sent ahead to each worker: it finds the next one waiting when it ends one.
constexpr std::size_t kBatchesAhead = 2;

// ---- The caller's side ---------------------------------------------------------------------

struct QueuedJob {
  std::uint64_t seq;
  bool ends_batch;
};

struct Worker {
  pid_t pid = -1;
  int socket = -1;
  Progress* progress = nullptr;
  std::deque<QueuedJob> queue;  // the jobs sent to it whose results have not come back, in order
  std::size_t batches = 0;      // the batches among them
  // When it last sent results, or was sent jobs with none outstanding: the wall-clock limit
  // counts from here when the progress page names none of its jobs.
  Clock::time_point heard;
  std::string received;  // the bytes of results not yet read whole

  bool holds(std::uint64_t seq) const {
    return std::any_of(queue.begin(), queue.end(),
                       [seq](const QueuedJob& q) { return q.seq == seq; });
  }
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
      if (exhausted && unsent_.empty() && delivered_ == produced_) return;
      wait_for_results();
    }
  }

 private:
  // Takes jobs from next() a little ahead of the workers, while the reorder window allows, and
  // sends them in batches to the workers with the fewest jobs outstanding.
  void hand_out_jobs(const NextJob& next, bool& exhausted) {
    const std::size_t window = std::max<std::size_t>(1, limits_.reorder_window);
    const std::size_t ahead = workers_.size() * kBatchesAhead * kMaxBatch;
    while (true) {
      while (!exhausted && unsent_.size() < ahead && produced_ - delivered_ < window) {
        auto job = next();
        if (!job) {
          exhausted = true;
          break;
        }
        jobs_.emplace(produced_, std::move(*job));
        unsent_.push_back(produced_++);
      }
      if (unsent_.empty()) return;
      Worker* least = nullptr;
      for (Worker& w : workers_) {
        if (w.batches < kBatchesAhead && (least == nullptr || w.queue.size() < least->queue.size()))
          least = &w;
      }
      if (least == nullptr) return;
      send_batch(*least, batch_size());
    }
  }

  // The smallest of: about kBatchTime of work, by the time the jobs have taken so far; a share
  // of the jobs not yet sent small enough that every worker gets some, which matters when few
  // are left; and a size that keeps at most half the reorder window at the workers, so that one
  // that ends a batch finds room for the next while an earlier job holds the delivery up.
  std::size_t batch_size() const {
    const std::size_t lanes = workers_.size() * kBatchesAhead;
    std::size_t size = std::max<std::size_t>(1, limits_.reorder_window) / (2 * lanes);
    size = std::min(size, (unsent_.size() + lanes - 1) / lanes);
    if (job_time_ == Clock::duration::zero()) return 1;
    const auto per_batch = std::chrono::duration_cast<Clock::duration>(kBatchTime) / job_time_;
    return std::clamp<std::size_t>(std::min<std::size_t>(size, per_batch), 1, kMaxBatch);
  }

  void spawn(Worker& w) {
    int sockets[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) {
      throw std::runtime_error(
          fmt::format("cannot make a worker's socket: {}", std::strerror(errno)));
    }
    Progress* progress = map_progress();
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(sockets[0]);
      ::close(sockets[1]);
      unmap_progress(progress);
      throw std::runtime_error(
          fmt::format("cannot start a worker process: {}", std::strerror(errno)));
    }
    if (pid == 0) {
      ::close(sockets[0]);
      for (const Worker& other : workers_) {
        if (other.socket >= 0) ::close(other.socket);
        unmap_progress(other.progress);
      }
      worker_main(sockets[1], parent, *progress, work_, limits_);
    }
    ::close(sockets[1]);
    w.pid = pid;
    w.socket = sockets[0];
    w.progress = progress;
    w.received.clear();
  }

  // Sends the next `count` unsent jobs to `w` as one batch, starting a worker there first if
  // none runs. A worker found dead when a batch is sent is handled as if it had died doing the
  // job its progress page names.
  void send_batch(Worker& w, std::size_t count) {
    std::string message;
    std::vector<std::uint64_t> batch;
    for (std::size_t i = 0; i < count && !unsent_.empty(); ++i) {
      batch.push_back(unsent_.front());
      unsent_.pop_front();
      append_job(message, batch.back(), i + 1 == count || unsent_.empty(), jobs_.at(batch.back()));
    }
    const bool idle = w.queue.empty();
    if (w.pid < 0) spawn(w);
    bool sent = write_all(w.socket, message);
    if (!sent && idle) {
      // It died with nothing to do, so no job of this batch ended it: try a fresh one once.
      retire(w, true);
      spawn(w);
      sent = write_all(w.socket, message);
    }
    for (std::size_t i = 0; i < batch.size(); ++i) {
      w.queue.push_back({batch[i], i + 1 == batch.size()});
    }
    ++w.batches;
    if (idle) w.heard = Clock::now();
    if (!sent) lose(w, false);
  }

  // Closes the worker's socket and reaps it (killing it first when `kill_first`); returns its
  // wait status. Its progress page stays, for lose() to read.
  static int reap(Worker& w, bool kill_first) {
    int status = 0;
    if (kill_first) ::kill(w.pid, SIGKILL);
    ::close(w.socket);
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
  }

  static void retire(Worker& w, bool kill_first) {
    if (w.pid < 0) return;
    reap(w, kill_first);
    unmap_progress(w.progress);
    w = Worker{};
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

  // The worker died, or was killed: the job its progress page names gets the fault (the first
  // of its queue when the page names none of them, so that every death ends a job), and every
  // other job it held goes back to be sent again.
  void lose(Worker& w, bool killed_for_time) {
    if (w.pid < 0) return;
    const int status = reap(w, killed_for_time);
    const std::uint64_t doing = w.progress->job.load(std::memory_order_acquire);
    const bool named = w.holds(doing);
    const std::deque<QueuedJob> queue = std::move(w.queue);
    unmap_progress(w.progress);
    w = Worker{};
    if (queue.empty()) return;
    const std::uint64_t faulted = named ? doing : queue.front().seq;
    outcomes_[faulted] = classify(status, killed_for_time);
    for (const QueuedJob& q : queue) {
      if (q.seq != faulted) unsent_.push_back(q.seq);
    }
    std::sort(unsent_.begin(), unsent_.end());
  }

  // When the wall-clock limit ends the job `w` is doing: it counts from the start of the job
  // its progress page names, or from when it was last heard from.
  Clock::time_point deadline(const Worker& w, Clock::time_point now) const {
    Clock::time_point start = w.heard;
    if (w.holds(w.progress->job.load(std::memory_order_acquire))) {
      const Clock::time_point started{
          Clock::duration(w.progress->started.load(std::memory_order_relaxed))};
      if (started <= now) start = std::max(start, started);
    }
    return start + std::chrono::duration_cast<Clock::duration>(
                       std::chrono::duration<double>(limits_.wall_seconds));
  }

  // Reads what the busy workers send until results arrive or a deadline passes.
  void wait_for_results() {
    std::vector<pollfd> fds;
    std::vector<Worker*> owners;
    const auto now = Clock::now();
    Clock::time_point earliest = Clock::time_point::max();
    for (Worker& w : workers_) {
      if (w.queue.empty()) continue;
      fds.push_back({w.socket, POLLIN, 0});
      owners.push_back(&w);
      earliest = std::min(earliest, deadline(w, now));
    }
    if (fds.empty()) return;
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(earliest - now).count();
    const int timeout_ms = static_cast<int>(std::clamp<long long>(wait + 1, 0, 60'000));
    if (::poll(fds.data(), fds.size(), timeout_ms) < 0 && errno != EINTR) {
      throw std::runtime_error(fmt::format("poll on the workers failed: {}", std::strerror(errno)));
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) != 0) read_from(*owners[i]);
    }
    const auto later = Clock::now();
    for (Worker& w : workers_) {
      if (!w.queue.empty() && later >= deadline(w, later)) lose(w, true);
    }
  }

  void read_from(Worker& w) {
    if (!read_some(w.socket, w.received)) {
      lose(w, false);
      return;
    }
    std::size_t used = 0;
    std::size_t count = 0;
    std::string payload;
    while (!w.queue.empty() && take_message(w.received, used, payload)) {
      JobOutcome outcome;
      outcome.status = JobStatus::Ok;
      outcome.payload = std::move(payload);
      outcomes_[w.queue.front().seq] = std::move(outcome);
      if (w.queue.front().ends_batch) --w.batches;
      w.queue.pop_front();
      ++count;
    }
    w.received.erase(0, used);
    if (count == 0) return;
    // The worker was busy since it was last heard from: its jobs took that time between them.
    const auto now = Clock::now();
    const Clock::duration sample = (now - w.heard) / static_cast<Clock::rep>(count);
    job_time_ = job_time_ == Clock::duration::zero() ? sample : (3 * job_time_ + sample) / 4;
    w.heard = now;
  }

  const Work& work_;
  const WorkerLimits& limits_;
  std::vector<Worker> workers_;
  std::map<std::uint64_t, std::string> jobs_;
  std::map<std::uint64_t, JobOutcome> outcomes_;
  std::deque<std::uint64_t> unsent_;  // jobs taken from next(), or left by a dead worker, to send
  std::uint64_t produced_ = 0;
  std::uint64_t delivered_ = 0;
  Clock::duration job_time_{};  // what a job has taken, a moving average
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
