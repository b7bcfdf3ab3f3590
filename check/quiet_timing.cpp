#include "check/quiet_timing.h"

#include <algorithm>
#include <limits>

namespace shadecheck::check {

namespace {

double median_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

// One judgement's timing fields.
struct JudgedTiming {
  double backend_first_frame_ms, reference_ms, reference_setup_ms, reference_pass_ms, compare_ms,
      fidelity_ms;
  double judged_ms() const { return reference_ms + compare_ms; }
};

// One round: the median of its steady frames, and its judgement of median time.
struct Round {
  double frame_ms;
  JudgedTiming judged;
  double ratio() const {  // (never NaN: the sort below needs an order)
    return frame_ms > 0.0 ? judged.judged_ms() / frame_ms : std::numeric_limits<double>::infinity();
  }
};

JudgedTiming middle_judgement(std::vector<JudgedTiming> judged) {
  std::sort(judged.begin(), judged.end(), [](const JudgedTiming& a, const JudgedTiming& b) {
    return a.judged_ms() < b.judged_ms();
  });
  return judged[judged.size() / 2];
}

}  // namespace

void time_runs_alone(const std::vector<PreparedProgram>& programs, const std::vector<DrawJob>& jobs,
                     const std::vector<runner::DrawRequest>& requests,
                     const runner::IsolationLimits& limits, const CheckOptions& options,
                     std::vector<ProgramRun>& runs) {
  std::vector<runner::DrawRequest> timed = requests;
  for (auto& r : timed) {
    r.timed_frames = kQuietTimedFrames;
    r.timing_budget_ms = kQuietFrameBudgetMs;
  }
  ReferenceBuffers buffers;  // reused round after round, as a judging thread of the check does
  buffers.keep_images = options.images;
  buffers.plain = options.plain;
  for (std::size_t j = 0; j < jobs.size() && j < runs.size(); ++j) {
    ProgramRun& run = runs[j];
    if (options.progress) options.progress(CheckProgress{j + 1, jobs.size(), run, true});
    if (!run.info || run.reference_ms <= 0.0) continue;  // no frame was judged: nothing to time
    const PreparedProgram& program = programs[jobs[j].program];
    std::vector<Round> rounds;
    int round = 0;
    for (; round < kQuietRounds; ++round) {
      auto results = runner::run_isolated_range(jobs[j].backend, timed, jobs[j].program, 1, limits);
      if (results.empty() || results.front().status != runner::RunStatus::Ok ||
          !results.front().frame || !results.front().info)
        break;
      const runner::FrameResult& frame = *results.front().frame;
      std::vector<double> frames = frame.frame_times_ms;
      if (frames.empty()) frames.push_back(frame.frame_ms);
      ProgramRun scratch;  // the figures are the check's; only the times are wanted here
      std::vector<JudgedTiming> judged;
      // The first judgement is not timed: the fork for the draw left every page this process had
      // written copy-on-write, so its stores fault page by page (10 ms and more, against a pass
      // of about 1 ms), and the pass's threads start again after a fork: costs of the isolation,
      // not of the reference. The backend's frames are steady ones likewise.
      for (int judgement = 0; judgement <= kQuietJudgements; ++judgement) {
        judge_frame(program.plan, frame, *results.front().info, program.declared_fragment_precision,
                    scratch, buffers);
        if (judgement > 0)
          judged.push_back({frame.first_frame_ms, scratch.reference_ms, scratch.reference_setup_ms,
                            scratch.reference_pass_ms, scratch.compare_ms,
                            scratch.fidelity ? scratch.fidelity->ms : 0.0});
      }
      rounds.push_back({median_of(frames), middle_judgement(std::move(judged))});
    }
    if (round != kQuietRounds) continue;
    // The two sides of a round are timed within a second of each other, so a slow spell of the
    // machine (they last seconds) moves both: the round of median ratio gives both figures.
    std::sort(rounds.begin(), rounds.end(),
              [](const Round& a, const Round& b) { return a.ratio() < b.ratio(); });
    const Round& middle = rounds[rounds.size() / 2];
    run.backend_frame_ms = middle.frame_ms;
    run.backend_first_frame_ms = middle.judged.backend_first_frame_ms;
    run.reference_ms = middle.judged.reference_ms;
    run.reference_setup_ms = middle.judged.reference_setup_ms;
    run.reference_pass_ms = middle.judged.reference_pass_ms;
    run.compare_ms = middle.judged.compare_ms;
    if (run.fidelity) run.fidelity->ms = middle.judged.fidelity_ms;
    run.timing_quiet = true;
  }
}

}  // namespace shadecheck::check
