#include "fastpath/thread_team.h"

#include <immintrin.h>
#include <pthread.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <system_error>

namespace shadecheck::fastpath {

namespace {

// Every team, for the fork handler.
std::mutex& teams_mutex() {
  static std::mutex m;
  return m;
}
std::vector<ThreadTeam*>& teams() {
  static std::vector<ThreadTeam*> t;
  return t;
}

void register_fork_handler() {
  static std::once_flag once;
  std::call_once(once, [] { pthread_atfork(&ThreadTeam::end_all_threads, nullptr, nullptr); });
}

// Waking a sleeping thread took about 55 us on the 2-core virtual machine this was measured on.
// So a thread that has just finished a job polls this long for the next before it sleeps (a
// failing frame runs its pass again at once), and so does the caller for the team's last share.
constexpr auto kPoll = std::chrono::microseconds(50);

// Waits until `value` differs from `seen`, polling for kPoll first; returns the new value.
std::uint32_t wait_for_change(const std::atomic<std::uint32_t>& value, std::uint32_t seen) {
  const auto until = std::chrono::steady_clock::now() + kPoll;
  for (int i = 0;; ++i) {
    const std::uint32_t now = value.load(std::memory_order_acquire);
    if (now != seen) return now;
    _mm_pause();
    if (i % 64 == 63 && std::chrono::steady_clock::now() > until) break;
  }
  for (;;) {
    value.wait(seen, std::memory_order_acquire);
    const std::uint32_t now = value.load(std::memory_order_acquire);
    if (now != seen) return now;
  }
}

}  // namespace

unsigned ThreadTeam::cores() { return std::clamp(std::thread::hardware_concurrency(), 1U, 16U); }

ThreadTeam::ThreadTeam(unsigned threads) : size_(std::max(1U, threads)) {
  register_fork_handler();
  std::lock_guard lock(teams_mutex());
  teams().push_back(this);
}

ThreadTeam::~ThreadTeam() {
  std::lock_guard lock(teams_mutex());
  end_threads();
  std::erase(teams(), this);
}

void ThreadTeam::end_all_threads() {
  std::lock_guard lock(teams_mutex());
  for (ThreadTeam* team : teams()) team->end_threads();
}

void ThreadTeam::start() {
  const std::uint32_t now = generation_.load(std::memory_order_relaxed);
  for (unsigned i = 1; i < size_; ++i) {
    try {
      threads_.emplace_back([this, i, now] { serve(i, now); });
    } catch (const std::system_error&) {
      break;  // no thread to be had: the caller runs the shares that have none
    }
  }
}

void ThreadTeam::end_threads() {
  if (threads_.empty()) return;
  ending_ = true;
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
  ending_ = false;
}

void ThreadTeam::serve(unsigned share, std::uint32_t seen) {
  for (;;) {
    seen = wait_for_change(generation_, seen);
    if (ending_) return;
    if (share < shares_) call_(job_, share);
    if (remaining_.fetch_sub(1, std::memory_order_acq_rel) == 1) remaining_.notify_one();
  }
}

void ThreadTeam::run_shares(unsigned shares, Call call, void* job) {
  if (size_ <= 1 || shares <= 1) {
    for (unsigned s = 0; s < shares; ++s) call(job, s);
    return;
  }
  if (threads_.empty()) start();
  const auto team_threads = static_cast<std::uint32_t>(threads_.size());
  call_ = call;
  job_ = job;
  shares_ = shares;
  remaining_.store(team_threads, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  call(job, 0);
  for (unsigned s = team_threads + 1; s < shares; ++s) call(job, s);  // shares with no thread
  for (std::uint32_t left = remaining_.load(std::memory_order_acquire); left != 0;
       left = remaining_.load(std::memory_order_acquire))
    wait_for_change(remaining_, left);
}

}  // namespace shadecheck::fastpath
