// What the reference's number types ask of the values they carry. BoundedValue's rules
// (bounded.h) and the fp16 model's rounding (precision.h) are written once, as templates over an
// Ops that names the value type and its few operations: ScalarOps here, for one double, and the
// batched kernels' own for one double per fragment (fastpath/batch.h's Batch). A comparison of
// values gives a bool here and a mask of lanes there; select() and any() read either.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

// The batched kernels keep a value's lanes in registers only where these functions are inlined
// into the loop; GCC's own heuristics leave the larger ones (normalize) as calls.
#define SHADECHECK_VALUE_INLINE [[gnu::always_inline]] inline

// A batch instantiates these templates only inside the file of its kernel (fastpath/batch.h says
// why the ABI GCC warns about for 64-byte vectors never meets a caller built otherwise); the
// warning is raised where the template is written, here, not where the kernel instantiates it.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace shadecheck::reference {

struct ScalarOps {
  using Value = double;
  using Bits = std::uint64_t;  // unsigned, so that a carry into the sign bit wraps

  static double splat(double x) { return x; }
  static double abs(double x) { return std::fabs(x); }
  static double sqrt(double x) { return std::sqrt(x); }
  static double select(bool yes_where, double yes, double no) { return yes_where ? yes : no; }
  static bool any(bool m) { return m; }
  static bool all(bool m) { return m; }
  static bool finite(double x) { return std::isfinite(x); }
  static bool is_nan(double x) { return std::isnan(x); }
  static Bits bits(double x) { return std::bit_cast<Bits>(x); }
  static double from_bits(Bits b) { return std::bit_cast<double>(b); }
};

}  // namespace shadecheck::reference
