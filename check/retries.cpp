#include "check/retries.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "check/fidelity.h"
#include "check/parallel_run.h"
#include "check/port_run.h"
#include "check/read_program.h"

namespace shadecheck::check {

namespace {

bool retried(const ProgramRun& run) { return is_failure(run.judgement.verdict); }

// The runs of `scene_files` drawn again on `backend` as the first try drew them: each program,
// or with options.port its port beside the original.
std::vector<ProgramRun> draw(const std::vector<std::string>& scene_files,
                             const CheckOptions& options, runner::BackendKind backend,
                             std::vector<std::size_t>& drawn) {
  CheckResult tries;
  if (options.port) {
    std::vector<PortProgram> programs;
    for (std::size_t k = 0; k < scene_files.size(); ++k) {
      Diagnostics ignored;  // read once already: what it says is in the first try's report
      auto prepared = prepare_port(scene_files[k], *options.port, ignored);
      if (!prepared) continue;
      programs.push_back(std::move(*prepared));
      drawn.push_back(k);
    }
    const runner::IsolationLimits limits = port_limits(programs, options.timeout_seconds);
    bool input_error = false;
    tries.runs = run_ports(programs, *options.port, backend, limits, input_error, options.plain);
  } else {
    std::vector<PreparedProgram> programs;
    for (std::size_t k = 0; k < scene_files.size(); ++k) {
      Diagnostics ignored;
      auto read = read_program(scene_files[k], ignored);
      if (!read) continue;
      programs.push_back({std::move(read->plan), std::move(read->declared_fragment_precision)});
      drawn.push_back(k);
    }
    CheckOptions again = options;
    again.backends = {backend};
    again.images = false;
    again.quiet_timing = false;
    again.progress = {};
    run_programs(programs, again, tries);
  }
  if (options.strict) apply_strict(tries);
  return std::move(tries.runs);
}

// The verdicts of the runs at `which` (indices into result.runs) drawn again, in that order.
std::vector<Verdict> draw_again(const CheckOptions& options, const CheckResult& result,
                                const std::vector<std::size_t>& which) {
  std::vector<Verdict> verdicts(which.size(), Verdict::BackendError);
  // By backend, as the check runs them: one run_programs call per backend with its programs.
  std::map<runner::BackendKind, std::vector<std::size_t>> by_backend;
  for (std::size_t k = 0; k < which.size(); ++k)
    by_backend[result.runs[which[k]].backend].push_back(k);
  for (const auto& [backend, slots] : by_backend) {
    std::vector<std::string> scene_files;
    for (std::size_t k : slots) scene_files.push_back(result.runs[which[k]].scene_file);
    std::vector<std::size_t> drawn;  // the index into scene_files of each run drawn
    const std::vector<ProgramRun> runs = draw(scene_files, options, backend, drawn);
    for (std::size_t j = 0; j < runs.size() && j < drawn.size(); ++j)
      verdicts[slots[drawn[j]]] = runs[j].judgement.verdict;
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
