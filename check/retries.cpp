#include "check/retries.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "check/fidelity.h"
#include "check/parallel_run.h"
#include "check/read_program.h"

namespace shadecheck::check {

namespace {

bool retried(const ProgramRun& run) { return !run.port && is_failure(run.judgement.verdict); }

// The verdicts of the runs at `which` (indices into result.runs) drawn again, in that order.
std::vector<Verdict> draw_again(const CheckOptions& options, const CheckResult& result,
                                const std::vector<std::size_t>& which) {
  std::vector<Verdict> verdicts(which.size(), Verdict::BackendError);
  // By backend, as the check runs them: one run_programs call per backend with its programs.
  std::map<runner::BackendKind, std::vector<std::size_t>> by_backend;
  for (std::size_t k = 0; k < which.size(); ++k)
    by_backend[result.runs[which[k]].backend].push_back(k);
  for (const auto& [backend, slots] : by_backend) {
    std::vector<PreparedProgram> programs;
    std::vector<std::size_t> drawn;  // the slot of each program
    for (std::size_t k : slots) {
      Diagnostics ignored;  // read once already: what it says is in the first try's report
      auto read = read_program(result.runs[which[k]].scene_file, ignored);
      if (!read) continue;
      programs.push_back({std::move(read->plan), std::move(read->declared_fragment_precision)});
      drawn.push_back(k);
    }
    CheckOptions again = options;
    again.backends = {backend};
    again.images = false;
    again.quiet_timing = false;
    again.progress = {};
    CheckResult tries;
    run_programs(programs, again, tries);
    if (options.strict) apply_strict(tries);
    for (std::size_t j = 0; j < tries.runs.size() && j < drawn.size(); ++j)
      verdicts[drawn[j]] = tries.runs[j].judgement.verdict;
  }
  return verdicts;
}

}  // namespace

void retry_failures(const CheckOptions& options, std::size_t retries, CheckResult& result) {
  std::vector<std::vector<Verdict>> seen(result.runs.size());
  for (std::size_t i = 0; i < result.runs.size(); ++i)
    seen[i].push_back(result.runs[i].judgement.verdict);
  for (std::size_t attempt = 0; attempt < retries; ++attempt) {
    // Only the runs whose tries have agreed so far: a flaky one is known already.
    std::vector<std::size_t> which;
    for (std::size_t i = 0; i < result.runs.size(); ++i) {
      const bool agreed = std::all_of(seen[i].begin(), seen[i].end(),
                                      [&](Verdict v) { return v == seen[i].front(); });
      if (retried(result.runs[i]) && agreed) which.push_back(i);
    }
    if (which.empty()) break;
    const auto verdicts = draw_again(options, result, which);
    for (std::size_t k = 0; k < which.size(); ++k) seen[which[k]].push_back(verdicts[k]);
  }
  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    if (seen[i].size() < 2) continue;
    std::string list;
    for (Verdict v : seen[i]) list += (list.empty() ? "" : ", ") + std::string(to_string(v));
    ProgramRun& run = result.runs[i];
    const bool flaky = std::any_of(seen[i].begin(), seen[i].end(),
                                   [&](Verdict v) { return v != seen[i].front(); });
    if (flaky) {
      run.judgement.reason =
          fmt::format("Flaky: {} tries gave {}. The figures are the first try's: {}",
                      seen[i].size(), list, run.judgement.reason);
      run.judgement.verdict = Verdict::Flaky;
    } else {
      run.judgement.reason += fmt::format(" The same in {} more tries.", seen[i].size() - 1);
    }
  }
}

}  // namespace shadecheck::check
