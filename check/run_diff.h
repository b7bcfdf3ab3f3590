// What changed between two `shadecheck check --json` results, run by run: the comparison a pull
// request's check makes against its base branch's. A run is one program on one backend.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadecheck::check {

enum class RunChange {
  Regression,  // passed before and fails now, or a new run that fails
  Fixed,       // failed before and passes now
  Changed,     // failed before and fails now with another verdict
  Added,       // a new run that passes
  Removed,     // a run the new result no longer has
  Moved,       // the same verdict, with an error or a bound that moved beyond the threshold
};

struct RunDelta {
  RunChange change = RunChange::Changed;
  std::string program;
  std::string backend;
  std::string old_verdict;  // empty for an added run
  std::string new_verdict;  // empty for a removed run
  // For Moved: which figure ("max_abs_error" or "max_bound"), its old and new values.
  std::string figure;
  double old_value = 0.0;
  double new_value = 0.0;
  std::string reason;  // the new run's reason, for a regression
};

struct DiffOptions {
  // A figure has moved when new/old or old/new exceeds 1 + threshold (and both are above
  // kFloor, so that changes among values at rounding level are not reported).
  double threshold = 0.5;
};

struct RunDiff {
  std::vector<RunDelta> deltas;  // regressions first, then in the order the changes are listed
  int unchanged = 0;
  bool has_regression() const;
};

// Compares two result documents (each already checked to be one: an object with a "results"
// array whose entries have "program", "backend" and "verdict" strings).
RunDiff diff_results(const nlohmann::json& old_result, const nlohmann::json& new_result,
                     const DiffOptions& options);

std::string_view to_string(RunChange change);

// The diff in each output format.
std::string diff_text(const RunDiff& diff);
nlohmann::json diff_json(const RunDiff& diff);
std::string diff_markdown(const RunDiff& diff);
std::string diff_html(const RunDiff& diff);

}  // namespace shadecheck::check
