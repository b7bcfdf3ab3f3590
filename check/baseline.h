// Known failures of a backend, accepted: on a real driver some runs fail for reasons outside the
// program (a driver's own rounding, a bug it has), and a check that fails on every run of them
// says nothing new. A baseline lists each run's expected verdict; a run that fails as listed is
// an expected failure, one listed as failing that now passes is an unexpected pass, and any
// other failure fails the check as without a baseline.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "check/conformance.h"
#include "report/diagnostic.h"

namespace shadecheck::check {

// One line of a baseline file: `PROGRAM BACKEND VERDICT`.
struct BaselineEntry {
  std::string program;
  std::string backend;
  std::string verdict;
  int line = 0;
};

struct Baseline {
  std::string file;
  std::vector<BaselineEntry> entries;
};

// The file `check --write-baseline` writes: a comment saying what it is, then one line per run,
// sorted by program and backend, so that a change to it reads as a diff of lines.
std::string baseline_text(const CheckResult& result);

// Reads a baseline, or reports at its line what is wrong (`baseline` diagnostics): a line without
// three fields, an unknown verdict, a run listed twice. A file over 16 MiB is refused unread.
std::optional<Baseline> read_baseline(const std::filesystem::path& path, Diagnostics& diags);

struct BaselineSummary {
  int expected_failures = 0;
  int unexpected_passes = 0;
  // Listed runs this check did not run (another shard, a program since removed): a note each.
  std::vector<BaselineEntry> unmatched;
};

// Marks each run of `result` ProgramRun::baseline as "expected-fail", "unexpected-pass" or
// leaves it empty, and counts them.
BaselineSummary apply_baseline(const Baseline& baseline, CheckResult& result);

// Whether a run fails the check: a failing verdict that the baseline did not expect, or with
// `strict`, an unexpected pass.
bool fails_check(const ProgramRun& run, bool strict);

}  // namespace shadecheck::check
