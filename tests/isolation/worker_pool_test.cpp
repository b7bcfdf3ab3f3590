#include "isolation/worker_pool.h"

#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "isolation/sanitizer.h"

#include <gtest/gtest.h>

#include "report/diagnostic_wire.h"

namespace shadecheck::isolation {
namespace {

// Jobs "0" .. "count-1", delivered as (job, outcome) pairs.
std::vector<std::pair<std::string, JobOutcome>> run(int count, const Work& work,
                                                    const WorkerLimits& limits) {
  int next = 0;
  std::vector<std::pair<std::string, JobOutcome>> delivered;
  run_jobs(
      [&]() -> std::optional<std::string> {
        return next < count ? std::optional(std::to_string(next++)) : std::nullopt;
      },
      work,
      [&](const std::string& job, JobOutcome outcome) {
        delivered.emplace_back(job, std::move(outcome));
      },
      limits);
  return delivered;
}

TEST(WorkerPool, DeliversInOrderWhateverFinishesFirst) {
  WorkerLimits limits;
  limits.workers = 4;
  limits.reorder_window = 3;
  // Early jobs take longest, so later ones finish first and must wait.
  const auto delivered = run(
      40,
      [](const std::string& job) {
        ::usleep(static_cast<useconds_t>((40 - std::stoi(job)) * 300));
        return "done " + job + " in " + std::to_string(::getpid());
      },
      limits);
  ASSERT_EQ(delivered.size(), 40u);
  std::set<std::string> workers;
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(delivered[static_cast<std::size_t>(i)].first, std::to_string(i));
    EXPECT_EQ(delivered[static_cast<std::size_t>(i)].second.status, JobStatus::Ok);
    const auto& payload = delivered[static_cast<std::size_t>(i)].second.payload;
    EXPECT_TRUE(payload.starts_with("done " + std::to_string(i) + " in ")) << payload;
    workers.insert(payload.substr(payload.rfind(' ') + 1));
  }
  EXPECT_GT(workers.size(), 1u) << "the jobs were spread over several workers";
  EXPECT_EQ(workers.count(std::to_string(::getpid())), 0u) << "no job ran in the caller";
}

TEST(WorkerPool, AFaultCostsOnlyItsJobAndTheWorkerIsReplaced) {
  WorkerLimits limits;
  limits.workers = 2;
  limits.cpu_seconds = 1;
  limits.address_space_bytes = std::size_t{512} << 20;
  const auto delivered = run(
      8,
      [](const std::string& job) -> std::string {
        if (job == "1") ::raise(SIGSEGV);
        if (job == "3") ::abort();
        if (job == "5") {
          volatile unsigned long spin = 0;
          for (;;) spin = spin + 1;
        }
        if (job == "6") {
          std::vector<std::unique_ptr<char[]>> hoard;
          for (;;) hoard.emplace_back(new char[std::size_t{64} << 20]);
        }
        return std::string(1 << 20, 'a');  // a result larger than a socket's buffer
      },
      limits);
  ASSERT_EQ(delivered.size(), 8u);
  for (const char* ok : {"0", "2", "4", "7"}) {
    EXPECT_EQ(delivered[std::stoul(ok)].second.status, JobStatus::Ok) << ok;
    EXPECT_EQ(delivered[std::stoul(ok)].second.payload.size(), std::size_t{1} << 20);
  }
  EXPECT_EQ(delivered[1].second.status, JobStatus::Crashed);
  EXPECT_EQ(delivered[1].second.signal, SIGSEGV);
  EXPECT_EQ(delivered[3].second.signal, SIGABRT);
  EXPECT_EQ(delivered[5].second.status, JobStatus::Timeout);
  EXPECT_EQ(delivered[5].second.limit_seconds, 1.0);
  if (!kAddressSanitizerBuild) {
    EXPECT_EQ(delivered[6].second.status, JobStatus::OutOfMemory);
  }
  EXPECT_EQ(describe_signal(SIGSEGV), "signal 11, SIGSEGV");
}

TEST(WorkerPool, AWorkerBlockedWithoutCpuMeetsTheWallClockLimit) {
  WorkerLimits limits;
  limits.workers = 1;
  limits.wall_seconds = 0.3;
  const auto delivered = run(
      2,
      [](const std::string& job) {
        if (job == "0") ::pause();
        return job;
      },
      limits);
  ASSERT_EQ(delivered.size(), 2u);
  EXPECT_EQ(delivered[0].second.status, JobStatus::Timeout);
  EXPECT_EQ(delivered[0].second.limit_seconds, 0.3);
  EXPECT_EQ(delivered[1].second.payload, "1");
}

// Spins until this process has used `seconds` more CPU time.
void use_cpu(double seconds) {
  const auto used = [] {
    timespec t{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
  };
  const double until = used() + seconds;
  while (used() < until) {
  }
}

// Quick jobs go to a worker many at a time, and it sends their results together: a job that
// faults among them must still be the only one to get the fault, and every other job's result
// must arrive once, in order, whichever worker ran it.
TEST(WorkerPool, AFaultInsideABatchCostsOnlyItsJob) {
  const std::set<int> crashing = {57, 58, 201, 399};
  for (std::size_t workers : {1u, 2u, 3u}) {
    WorkerLimits limits;
    limits.workers = workers;
    const auto delivered = run(
        400,
        [&](const std::string& job) {
          if (crashing.count(std::stoi(job))) ::raise(SIGSEGV);
          return "result of " + job;
        },
        limits);
    ASSERT_EQ(delivered.size(), 400u) << workers;
    for (int i = 0; i < 400; ++i) {
      const auto& [job, outcome] = delivered[static_cast<std::size_t>(i)];
      EXPECT_EQ(job, std::to_string(i)) << workers;
      if (crashing.count(i)) {
        EXPECT_EQ(outcome.status, JobStatus::Crashed) << workers << " " << i;
        EXPECT_EQ(outcome.signal, SIGSEGV) << workers << " " << i;
      } else {
        EXPECT_EQ(outcome.status, JobStatus::Ok) << workers << " " << i;
        EXPECT_EQ(outcome.payload, "result of " + job) << workers;
      }
    }
  }
}

TEST(WorkerPool, TheTimeLimitsEndOnlyTheJobInsideABatchThatMeetsThem) {
  WorkerLimits limits;
  limits.workers = 2;
  limits.cpu_seconds = 1;
  const auto spun = run(
      200,
      [](const std::string& job) {
        if (job == "120") use_cpu(1e9);
        return job;
      },
      limits);
  ASSERT_EQ(spun.size(), 200u);
  for (std::size_t i = 0; i < spun.size(); ++i) {
    EXPECT_EQ(spun[i].second.status, i == 120 ? JobStatus::Timeout : JobStatus::Ok) << i;
    if (i != 120) {
      EXPECT_EQ(spun[i].second.payload, std::to_string(i));
    }
  }
  EXPECT_EQ(spun[120].second.limit_seconds, 1.0);

  limits.wall_seconds = 0.3;
  const auto blocked = run(
      200,
      [](const std::string& job) {
        if (job == "120") ::pause();
        return job;
      },
      limits);
  ASSERT_EQ(blocked.size(), 200u);
  for (std::size_t i = 0; i < blocked.size(); ++i) {
    EXPECT_EQ(blocked[i].second.status, i == 120 ? JobStatus::Timeout : JobStatus::Ok) << i;
  }
  EXPECT_EQ(blocked[120].second.limit_seconds, 0.3);
}

// Jobs 40 to 42 come after quick ones, so they share a batch; each stays under the one-second
// limit, and together they use more than a limit set once for the batch would allow.
TEST(WorkerPool, TheCpuTimeLimitIsRenewedForEachJobOfABatch) {
  WorkerLimits limits;
  limits.workers = 1;
  limits.cpu_seconds = 1;
  const auto delivered = run(
      60,
      [](const std::string& job) {
        const int n = std::stoi(job);
        if (n >= 40 && n <= 42) use_cpu(0.7);
        return job;
      },
      limits);
  ASSERT_EQ(delivered.size(), 60u);
  for (std::size_t i = 0; i < delivered.size(); ++i) {
    EXPECT_EQ(delivered[i].second.status, JobStatus::Ok) << i;
  }
}

TEST(DiagnosticWire, RoundTripsAndRefusesGarbage) {
  Diagnostics diags;
  diags.error("a.frag", 3, 7, "glsl-compile", "message with \xF0 bytes");
  diags.warning("", 0, 0, "unused-uniform", "");
  std::string bytes;
  encode_diagnostics(diags, bytes);
  std::string_view in = bytes;
  const auto back = decode_diagnostics(in);
  ASSERT_TRUE(back);
  EXPECT_TRUE(in.empty());
  ASSERT_EQ(back->items().size(), 2u);
  EXPECT_EQ(back->items()[0].message, diags.items()[0].message);
  EXPECT_EQ(back->items()[0].column, 7);
  EXPECT_EQ(back->items()[1].severity, Severity::Warning);
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    std::string_view truncated(bytes.data(), cut);
    EXPECT_FALSE(decode_diagnostics(truncated)) << cut;
  }
}

}  // namespace
}  // namespace shadecheck::isolation
