// Baselines: the file round-trips, each malformed line is reported at its line, and a run is an
// expected failure only when it fails with the verdict listed.
#include "check/baseline.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace shadecheck::check {
namespace {

ProgramRun run(const std::string& program, runner::BackendKind backend, Verdict verdict) {
  ProgramRun r;
  r.program = program;
  r.backend = backend;
  r.judgement.verdict = verdict;
  return r;
}

std::filesystem::path write(const std::string& text) {
  const auto path =
      std::filesystem::temp_directory_path() /
      ("shadecheck-baseline-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt");
  std::ofstream(path) << text;
  return path;
}

TEST(Baseline, WrittenFileReadsBack) {
  CheckResult result;
  result.runs = {run("B", runner::BackendKind::Softpipe, Verdict::FailTolerance),
                 run("A", runner::BackendKind::Llvmpipe, Verdict::Pass)};
  const std::string text = baseline_text(result);
  EXPECT_NE(text.find("A llvmpipe pass\nB softpipe fail-tolerance\n"), std::string::npos) << text;
  Diagnostics diags;
  const auto baseline = read_baseline(write(text), diags);
  ASSERT_TRUE(baseline);
  ASSERT_EQ(baseline->entries.size(), 2u);
  EXPECT_EQ(baseline->entries[1].verdict, "fail-tolerance");
  EXPECT_TRUE(diags.empty());
}

TEST(Baseline, MalformedLinesAreReportedAtTheirLine) {
  Diagnostics diags;
  EXPECT_FALSE(read_baseline(write("A llvmpipe pass\nB llvmpipe\nC llvmpipe fail-colour\n"
                                   "A llvmpipe fail-coverage\n"),
                             diags));
  ASSERT_EQ(diags.items().size(), 3u);
  EXPECT_EQ(diags.items()[0].line, 2);
  EXPECT_EQ(diags.items()[0].message, "expected PROGRAM BACKEND VERDICT");
  EXPECT_EQ(diags.items()[1].message, "unknown verdict 'fail-colour'");
  EXPECT_EQ(diags.items()[2].message, "A on llvmpipe is already listed at line 1");
  Diagnostics missing;
  EXPECT_FALSE(read_baseline("/nonexistent/baseline.txt", missing));
  EXPECT_EQ(missing.items().size(), 1u);
}

TEST(Baseline, OnlyTheListedVerdictIsExpected) {
  CheckResult result;
  result.runs = {run("A", runner::BackendKind::Llvmpipe, Verdict::FailTolerance),
                 run("B", runner::BackendKind::Llvmpipe, Verdict::FailCoverage),
                 run("C", runner::BackendKind::Llvmpipe, Verdict::Pass),
                 run("D", runner::BackendKind::Llvmpipe, Verdict::FailTolerance)};
  Diagnostics diags;
  const auto baseline = read_baseline(write("# known\nA llvmpipe fail-tolerance\n"
                                            "B llvmpipe fail-tolerance\nC llvmpipe timeout\n"
                                            "E softpipe crashed\n"),
                                      diags);
  ASSERT_TRUE(baseline);
  const BaselineSummary summary = apply_baseline(*baseline, result);
  EXPECT_EQ(result.runs[0].baseline, "expected-fail");
  EXPECT_EQ(result.runs[1].baseline, "");  // fails, but not as listed: a new failure
  EXPECT_EQ(result.runs[2].baseline, "unexpected-pass");
  EXPECT_EQ(result.runs[3].baseline, "");  // not listed
  EXPECT_EQ(summary.expected_failures, 1);
  EXPECT_EQ(summary.unexpected_passes, 1);
  ASSERT_EQ(summary.unmatched.size(), 1u);
  EXPECT_EQ(summary.unmatched[0].program, "E");
  EXPECT_FALSE(fails_check(result.runs[0], false));
  EXPECT_TRUE(fails_check(result.runs[1], false));
  EXPECT_FALSE(fails_check(result.runs[2], false));
  EXPECT_TRUE(fails_check(result.runs[2], true));
  EXPECT_TRUE(fails_check(result.runs[3], false));
}

}  // namespace
}  // namespace shadecheck::check
