// Stores for the report's images (the reference's colour and the error) in the one-pass
// comparison. Those images are written once a frame and read only when the report is written, so
// they are stored around the caches (non-temporal stores): a line is not read before it is
// written, and the pass's own rows stay in cache. About 3 MB a 400 x 400 frame.
//
// Non-temporal stores are weakly ordered: a thread that made them calls finish_streams() before
// another may read what they wrote.
#pragma once

#include <immintrin.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <new>

namespace shadecheck::fastpath {

// A std::vector<float>'s storage comes from operator new, aligned to this: every RGBA pixel of
// the image starts 16 bytes apart from there.
static_assert(__STDCPP_DEFAULT_NEW_ALIGNMENT__ >= 16);

// One RGBA pixel (16-byte aligned).
inline void stream_pixel(float* rgba, __m128 value) { _mm_stream_ps(rgba, value); }
inline void stream_pixel(float* rgba, float r, float g, float b, float a) {
  stream_pixel(rgba, _mm_setr_ps(r, g, b, a));
}

// One float anywhere.
inline void stream_float(float* to, float value) {
  _mm_stream_si32(reinterpret_cast<int*>(to), std::bit_cast<int>(value));
}

inline void stream_floats(float* to, const float* from, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) stream_float(to + i, from[i]);
}

// n copies of one float from `to` on: 16 bytes at a time between the unaligned ends.
inline void stream_fill(float* to, std::size_t n, float value) {
  std::size_t i = 0;
  for (; i < n && (reinterpret_cast<std::uintptr_t>(to + i) & 15) != 0; ++i)
    stream_float(to + i, value);
  const __m128 four = _mm_set1_ps(value);
  for (; i + 4 <= n; i += 4) _mm_stream_ps(to + i, four);
  for (; i < n; ++i) stream_float(to + i, value);
}

// Makes this thread's non-temporal stores visible before what follows (the end of its share).
inline void finish_streams() { _mm_sfence(); }

}  // namespace shadecheck::fastpath
