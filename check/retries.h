// `check --retries N`: each failing run drawn and judged again, up to N more times, for a driver
// whose answers vary from draw to draw (real GPUs through --backend egl). A run whose tries give
// different verdicts is `flaky`; one that fails the same way every time keeps its verdict.
#pragma once

#include <cstddef>

#include "check/conformance.h"

namespace shadecheck::check {

// Retries the failing runs of `result`, which run_check made with `options`; not for a port's
// runs (their draws carry the original's frame along). A flaky run keeps the first try's figures
// and images; its reason lists every try's verdict.
void retry_failures(const CheckOptions& options, std::size_t retries, CheckResult& result);

}  // namespace shadecheck::check
