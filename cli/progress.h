// The progress line of long runs (check, tradeoff, advise, lint and validate over many files):
// one line on standard error, rewritten in place, only where a person watches it.
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string_view>

namespace shadecheck::cli {

// A terminal, and not a CI log: CI systems set CI (GitHub, GitLab, Travis, CircleCI,
// Buildkite: "true"), and a log file would fill with carriage returns. Any value but "",
// "false" and "0" counts as CI. Pure, so the decision is tested without a terminal.
bool wants_progress(bool stderr_is_terminal, const char* ci_variable);

// The same for this process: isatty(2) and getenv("CI").
bool wants_progress();

// "[ 12/200]   3.4 s  what": rewritten with \r and cleared to the end of the line; finish()
// (or the destructor) wipes it so that the command's own output starts on a clean line.
class ProgressLine {
 public:
  ProgressLine(bool enabled, std::ostream& out);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  void update(std::size_t done, std::size_t total, std::string_view current);
  void finish();

 private:
  bool enabled_;
  bool shown_ = false;
  std::ostream& out_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace shadecheck::cli
