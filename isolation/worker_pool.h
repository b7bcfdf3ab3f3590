// Runs jobs in worker processes, so that what a hostile input does inside a library (a crash,
// a runaway loop, an allocation without end) ends one job and is reported as that job's
// outcome, while every other job still runs. lint, validate, compile, reflect and port run
// glslang, SPIRV-Tools and SPIRV-Cross this way: glslang 12 has crashed in its preprocessor on
// legal shaders, and in the command's own process it took every other file's results with it.
//
// Precondition: the caller runs no other thread when it calls run_jobs. The workers are plain
// fork()s of the caller and inherit its memory (what the caller prepared before, such as
// glslang's symbol tables, is shared copy-on-write); a replacement for a worker that died is
// forked the same way, from the same caller.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace shadecheck::isolation {

struct WorkerLimits {
  std::size_t workers = 1;
  // CPU time one job may take (RLIMIT_CPU, renewed before each job), and the wall-clock time
  // after which the caller kills the worker: a job blocked without using CPU meets the second.
  double cpu_seconds = 10.0;
  double wall_seconds = 30.0;
  // RLIMIT_AS of each worker; 0 leaves it unlimited (AddressSanitizer reserves terabytes of
  // address space up front, so its builds run without it).
  std::size_t address_space_bytes = std::size_t{2} << 30;
  // How many finished jobs may wait for an earlier, slower one before no more are handed out:
  // what the caller holds at once is bounded by this, not by the number of jobs.
  std::size_t reorder_window = 256;
};

// The default for workers: the cores this process may run on.
std::size_t available_cores();

enum class JobStatus {
  Ok,           // the work returned; `payload` is what it returned
  Crashed,      // the worker was ended by a signal or exited on its own
  Timeout,      // the job met the CPU-time or the wall-clock limit
  OutOfMemory,  // an allocation failed under the address-space limit
};

struct JobOutcome {
  JobStatus status = JobStatus::Crashed;
  std::string payload;         // exactly when Ok
  int signal = 0;              // the signal that ended the worker, when Crashed by one
  int exit_status = 0;         // the worker's exit status, when Crashed by exiting
  double limit_seconds = 0.0;  // the limit met, when Timeout
};

// Produces the next job's description (a path, an index), or nullopt when there are no more.
using NextJob = std::function<std::optional<std::string>()>;
// Runs in a worker: does the job and returns what the caller should get.
using Work = std::function<std::string(const std::string& job)>;
// Runs in the caller, once per job, in the order next() produced them, as soon as the job and
// every job before it are done.
using Deliver = std::function<void(const std::string& job, JobOutcome outcome)>;

// Runs every job next() produces on limits.workers processes, and returns when each has been
// delivered and every worker reaped. A worker that dies is replaced, and only the job it was
// doing is lost.
//
// Jobs go to a worker in batches of about 10 ms of work (one at a time when a job takes longer,
// fewer near the end so that the last jobs still spread over the workers), and a batch's results
// come back together, so deliver() is called in bursts. A worker records the job it is doing in
// a page shared with the caller; when it dies, the other jobs of its batch, done or not, go to
// another worker.
//
// Test hook: a worker honours SHADECHECK_TEST_WORKER_FAULT=KIND:TEXT, with KIND segv, hang
// or oom: on a job whose description contains TEXT, it faults that way instead of working,
// so that tests can provoke each fault without a library that has it. Nothing else sets it.
void run_jobs(const NextJob& next, const Work& work, const Deliver& deliver,
              const WorkerLimits& limits);

// "signal 11, SIGSEGV" and the like, for messages.
std::string describe_signal(int signal);

}  // namespace shadecheck::isolation
