// `shadecheck check --quiet-timing`: every run's two sides timed again once the check is done,
// one run at a time, with nothing else drawing or judging.
//
// Why: during the check the workers draw the next programs while the parent judges, on the same
// cores, so the report's timings there are contended (a judgement takes up to twice what it
// takes alone). Timed alone, the backend's frame and the reference and comparison of that frame
// are the figures the performance target is about (docs/check.md, Performance). The verdicts
// and figures stay the check's: only the timing fields are replaced.
#pragma once

#include <vector>

#include "check/parallel_run.h"
#include "runner/isolated_run.h"

namespace shadecheck::check {

// Rounds per run: each draws the program in a child of its own, as the check does, and judges
// the frame it read back kQuietJudgements times after one untimed judgement. A round's figures
// are the median of its steady frames (up to kQuietTimedFrames after the first two, or as many
// as kQuietFrameBudgetMs allows: softpipe takes 20-50 ms a frame) and the median of its timed
// judgements; the run's are the round's whose ratio of the two is the median (see
// time_runs_alone).
constexpr int kQuietRounds = 3;
constexpr int kQuietTimedFrames = 30;
constexpr double kQuietFrameBudgetMs = 100.0;
constexpr int kQuietJudgements = 5;

// Times every run in `runs` (indexed as `jobs`) that was judged from a frame. Must be called
// with no other thread running (run_isolated forks). A round whose draw fails leaves the run's
// contended figures, and the run is not marked timing_quiet. options.progress, when set, is
// called as each run's timing starts (with CheckProgress::timing set); options.images says
// whether the judgements write the report's images, as the check's did.
void time_runs_alone(const std::vector<PreparedProgram>& programs, const std::vector<DrawJob>& jobs,
                     const std::vector<runner::DrawRequest>& requests,
                     const runner::IsolationLimits& limits, const CheckOptions& options,
                     std::vector<ProgramRun>& runs);

}  // namespace shadecheck::check
