// The one diagnostic a file (or program) gets when the worker checking it did not return.
#pragma once

#include <string>

#include "isolation/worker_pool.h"
#include "report/diagnostic.h"

namespace shadecheck::isolation {

// Rule front-end-crash, front-end-timeout or front-end-out-of-memory, about `file`; `subject`
// is what the message says was being checked.
Diagnostic fault_diagnostic(const std::string& file, const JobOutcome& outcome,
                            const WorkerLimits& limits, std::string_view subject = "this file");

}  // namespace shadecheck::isolation
