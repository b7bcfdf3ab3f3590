// Lanes: two doubles operated on side by side (the GCC and Clang vector extension; one SSE2
// register on every x86-64). Each lane's operation is the IEEE double operation the scalar code
// performs, so a loop over channels written in lanes gives the scalar loop's bits; it only does
// two channels per instruction. No FMA is formed: the build targets plain x86-64.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>

namespace shadecheck::fastpath {

using Lanes = double __attribute__((vector_size(16)));
using LaneBits =
    std::int64_t __attribute__((vector_size(16)));  // comparisons give 0 or -1 per lane

// Lanes from two consecutive doubles.
inline Lanes load_lanes(const double* from) {
  Lanes l;
  std::memcpy(&l, from, sizeof l);
  return l;
}
inline Lanes broadcast(double x) { return Lanes{x, x}; }
inline Lanes abs(Lanes x) {
  return std::bit_cast<Lanes>(
      std::bit_cast<LaneBits>(x) &
      LaneBits{std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max()});
}
// std::max(a, b) lane by lane, NaN included: (a < b) ? b : a.
inline Lanes max_lanes(Lanes a, Lanes b) { return a < b ? b : a; }
inline bool any(LaneBits m) { return (m[0] | m[1]) != 0; }

}  // namespace shadecheck::fastpath
