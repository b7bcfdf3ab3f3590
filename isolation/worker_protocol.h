// What run_jobs (isolation/worker_pool.h) and its workers share: the messages between them, the
// page in which a worker records the job it is doing, the exit statuses a worker chooses, and
// the worker's loop. Used by isolation/ alone.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "isolation/worker_pool.h"

namespace shadecheck::isolation {

using Clock = std::chrono::steady_clock;

// Exit statuses a worker uses on purpose, clear of the shell's 126..165.
inline constexpr int kExitOutOfMemory = 97;
inline constexpr int kExitUncaught = 99;
inline constexpr int kExitPipeLost = 100;

// ---- Messages: an 8-byte length, then the bytes ---------------------------------------------

void append_message(std::string& out, std::string_view bytes);
// A job's message: a word with its sequence number and whether it ends its batch, then the job.
inline constexpr std::size_t kJobWord = sizeof(std::uint64_t);
void append_job(std::string& out, std::uint64_t seq, bool ends_batch, std::string_view job);

bool write_all(int fd, std::string_view bytes);
// Takes the message that starts at buffer[used] into `out` and advances `used` past it; false
// while the buffer holds only part of it.
bool take_message(const std::string& buffer, std::size_t& used, std::string& out);
// Appends what one read(2) gives to `buffer`; false at end of file or on an error.
bool read_some(int fd, std::string& buffer);

// ---- The progress page ---------------------------------------------------------------------

// The job a worker is doing and when it started it, in a page the worker shares with the caller
// (mapped MAP_SHARED before the fork). A worker holds the results of a batch until it ends, so
// when it dies this is how the caller knows which job killed it: that job alone gets the fault,
// and the others of the batch, done or not, go to another worker.
struct Progress {
  static constexpr std::uint64_t kBetweenJobs = ~std::uint64_t{0};
  std::atomic<std::uint64_t> job{kBetweenJobs};
  std::atomic<Clock::rep> started{0};
};
static_assert(std::atomic<std::uint64_t>::is_always_lock_free &&
                  std::atomic<Clock::rep>::is_always_lock_free,
              "lock-free atomics work between processes");

Progress* map_progress();
void unmap_progress(Progress* progress);

// ---- The worker ----------------------------------------------------------------------------

// A worker sends what it holds once it holds this much, even in the middle of a batch.
inline constexpr std::size_t kResultBytesHeld = std::size_t{64} << 10;

// Does the jobs that arrive on `socket` until it closes, sending the results of each batch
// together, and exits; never returns.
[[noreturn]] void worker_main(int socket, pid_t parent, Progress& progress, const Work& work,
                              const WorkerLimits& limits);

}  // namespace shadecheck::isolation
