#include "cli/progress.h"

#include <unistd.h>

#include <cstdlib>
#include <ostream>
#include <string>

#include <fmt/format.h>

namespace shadecheck::cli {

bool wants_progress(bool stderr_is_terminal, const char* ci_variable) {
  if (!stderr_is_terminal) return false;
  if (ci_variable == nullptr) return true;
  const std::string_view ci(ci_variable);
  return ci.empty() || ci == "false" || ci == "0";
}

bool wants_progress() { return wants_progress(::isatty(STDERR_FILENO) == 1, std::getenv("CI")); }

ProgressLine::ProgressLine(bool enabled, std::ostream& out) : enabled_(enabled), out_(out) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(std::size_t done, std::size_t total, std::string_view current) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int width = static_cast<int>(std::to_string(total).size());
  out_ << fmt::format("\r\033[K[{:>{}}/{}] {:5.1f} s  {}", done, width, total, elapsed, current)
       << std::flush;
  shown_ = true;
}

void ProgressLine::finish() {
  if (!shown_) return;
  out_ << "\r\033[K" << std::flush;
  shown_ = false;
}

}  // namespace shadecheck::cli
