// ThreadTeam: every share runs once per job, jobs follow one another on the same threads, and a
// fork finds no team thread alive (the child may run the team's jobs itself).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "fastpath/thread_team.h"

namespace shadecheck::fastpath {
namespace {

std::size_t threads_of_this_process() {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/task")) ++n;
  return n;
}

TEST(ThreadTeam, EveryShareRunsOnceWhateverTheCounts) {
  for (unsigned size : {1U, 2U, 3U}) {
    ThreadTeam team(size);
    for (unsigned shares : {1U, 2U, 3U, 7U}) {
      for (int job = 0; job < 50; ++job) {
        std::vector<std::atomic<int>> runs(shares);
        team.run(shares, [&](unsigned s) { runs[s].fetch_add(1); });
        for (unsigned s = 0; s < shares; ++s)
          ASSERT_EQ(runs[s].load(), 1)
              << "team " << size << ", shares " << shares << ", share " << s;
      }
    }
  }
}

TEST(ThreadTeam, SharesRunSideBySideAndTheirWritesAreSeenAfterward) {
  ThreadTeam team(2);
  std::vector<std::thread::id> ids(2);
  std::vector<long> sums(2, 0);
  for (int job = 0; job < 20; ++job) {
    team.run(2, [&](unsigned s) {
      ids[s] = std::this_thread::get_id();
      long sum = 0;
      for (long i = 0; i < 100000; ++i) sum += i % (s + 2);
      sums[s] = sum;
    });
    EXPECT_EQ(ids[0], std::this_thread::get_id());  // share 0 is the caller's
    EXPECT_NE(ids[1], ids[0]);
    EXPECT_EQ(sums[0], 50000);
    EXPECT_EQ(sums[1], 99999);
  }
}

TEST(ThreadTeam, AForkFindsNoTeamThreadAndBothSidesGoOn) {
  ThreadTeam team(3);
  const std::size_t before = threads_of_this_process();
  std::atomic<int> ran{0};
  team.run(3, [&](unsigned) { ran.fetch_add(1); });
  ASSERT_EQ(ran.load(), 3);
  ASSERT_EQ(threads_of_this_process(), before + 2);  // the team keeps its two threads
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child is the forking thread alone; the team starts its threads again.
    std::atomic<int> in_child{0};
    team.run(3, [&](unsigned) { in_child.fetch_add(1); });
    _exit(in_child.load() == 3 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(threads_of_this_process(), before);  // ended for the fork
  team.run(3, [&](unsigned) { ran.fetch_add(1); });
  EXPECT_EQ(ran.load(), 6);
}

}  // namespace
}  // namespace shadecheck::fastpath
