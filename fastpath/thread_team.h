// ThreadTeam: threads kept from job to job, so that a frame's pass over its rows (their
// rasterisation and their comparison) starts in microseconds instead of paying for new threads
// (clone, stack, the first touch of their memory) every frame.
//
// run(shares, job) calls job(s) once for every s in [0, shares): share 0 on the calling thread,
// the others on the team's threads, and returns when every share has. A share without a thread
// (more shares than threads, or one that could not be started) runs on the caller after its own.
//
// A team's threads do not outlive a fork: before any fork() of the process, every team's
// threads are ended (pthread_atfork), and the next run() starts them again, in the parent and
// the child alike. So a caller that forks (run_isolated asks for a process without threads)
// need not know that a team exists. (A fork while another thread is inside run() is not
// supported: the fork would end the threads that job is waiting on.)
#pragma once

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace shadecheck::fastpath {

class ThreadTeam {
 public:
  // `threads` counts the caller: a team of 1 runs everything on the caller.
  explicit ThreadTeam(unsigned threads);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  unsigned size() const { return size_; }
  // Every core of the machine, at most 16: the rows of a frame are independent.
  static unsigned cores();

  template <class Job>
  void run(unsigned shares, Job&& job) {
    run_shares(
        shares, [](void* j, unsigned s) { (*static_cast<Job*>(j))(s); }, &job);
  }

  // Ends the threads of every team (the fork handler's part; also for tests).
  static void end_all_threads();

 private:
  using Call = void (*)(void*, unsigned);
  void run_shares(unsigned shares, Call call, void* job);
  void start();
  void end_threads();
  void serve(unsigned share, std::uint32_t seen);

  unsigned size_ = 1;
  std::vector<std::thread> threads_;  // share i + 1 on threads_[i]
  // The job being run; `generation` announces a new one (or the end, with `ending`), and
  // `remaining` counts the team's threads still in it.
  Call call_ = nullptr;
  void* job_ = nullptr;
  unsigned shares_ = 0;
  std::atomic<std::uint32_t> generation_{0};
  std::atomic<std::uint32_t> remaining_{0};
  bool ending_ = false;
};

}  // namespace shadecheck::fastpath
