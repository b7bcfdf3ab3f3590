#include "fastpath/batch.h"

#include <atomic>

namespace shadecheck::fastpath {

namespace {
std::atomic<bool> baseline_only{false};
}  // namespace

bool has_x86_64_v4() {
#if defined(__SANITIZE_ADDRESS__)
  // Under ASan the baseline copy runs: with detect_stack_use_after_return, GCC's fake stack
  // frames are not 64-byte aligned, and the x86-64-v4 copy spills batches with aligned stores.
  return false;
#else
  static const bool cpu_has = __builtin_cpu_supports("x86-64-v4");
  return cpu_has && !baseline_only.load(std::memory_order_relaxed);
#endif
}

void use_baseline_batches(bool baseline) {
  baseline_only.store(baseline, std::memory_order_relaxed);
}

}  // namespace shadecheck::fastpath
