#include "isolation/fault_diagnostic.h"

#include <fmt/format.h>

namespace shadecheck::isolation {

Diagnostic fault_diagnostic(const std::string& file, const JobOutcome& outcome,
                            const WorkerLimits& limits, std::string_view subject) {
  Diagnostic d;
  d.file = file;
  switch (outcome.status) {
    case JobStatus::Timeout:
      d.rule = "front-end-timeout";
      d.message = fmt::format(
          "checking {} took more than {:g} s, the limit for one file; raise it with --file-timeout "
          "SECONDS",
          subject, outcome.limit_seconds);
      break;
    case JobStatus::OutOfMemory:
      d.rule = "front-end-out-of-memory";
      d.message =
          fmt::format("checking {} needed more than {} MiB of memory, the limit for one file",
                      subject, limits.address_space_bytes >> 20);
      break;
    default:
      d.rule = "front-end-crash";
      d.message = outcome.signal != 0
                      ? fmt::format("the GLSL front end crashed on {} ({})", subject,
                                    describe_signal(outcome.signal))
                      : fmt::format("the GLSL front end stopped on {} (exit status {})", subject,
                                    outcome.exit_status);
      break;
  }
  return d;
}

}  // namespace shadecheck::isolation
