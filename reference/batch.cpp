#include "reference/batch.h"

#include <atomic>

namespace shadecheck::reference {

namespace {
std::atomic<bool> baseline_only{false};
}  // namespace

bool has_x86_64_v4() {
  static const bool cpu_has = __builtin_cpu_supports("x86-64-v4");
  return cpu_has && !baseline_only.load(std::memory_order_relaxed);
}

void use_baseline_batches(bool baseline) { baseline_only.store(baseline, std::memory_order_relaxed); }

}  // namespace shadecheck::reference
