// libFuzzer's custom mutator hooks for the shader targets (lint, compile, port): two mutations in
// three are structure-aware (glsl_mutator.h), so that the inputs mostly stay shaders and reach the
// type checker and the rules behind the parser; the third is libFuzzer's own byte-level mutation,
// which still finds what the scanner and the preprocessor do with bytes no grammar would write.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "fuzz/glsl_mutator.h"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned int seed) {
  if (seed % 3 == 0 || size == 0) return LLVMFuzzerMutate(data, size, max_size);
  const std::string out = shadecheck::fuzz::mutate_glsl(
      std::string_view(reinterpret_cast<const char*>(data), size), seed, max_size);
  std::memcpy(data, out.data(), out.size());
  return out.size();
}

// A crossover that keeps both parents shaders: the second one's text after a line break is put
// after a line break of the first, so that a function or a declaration moves whole more often
// than not.
extern "C" std::size_t LLVMFuzzerCustomCrossOver(const std::uint8_t* data1, std::size_t size1,
                                                 const std::uint8_t* data2, std::size_t size2,
                                                 std::uint8_t* out, std::size_t max_out_size,
                                                 unsigned int seed) {
  const std::string_view first(reinterpret_cast<const char*>(data1), size1);
  const std::string_view second(reinterpret_cast<const char*>(data2), size2);
  std::size_t cut1 = first.find('\n', size1 == 0 ? 0 : seed % size1);
  cut1 = cut1 == std::string_view::npos ? size1 : cut1 + 1;
  std::size_t cut2 = second.find('\n', size2 == 0 ? 0 : (seed / 7) % size2);
  cut2 = cut2 == std::string_view::npos ? size2 : cut2 + 1;
  std::string joined(first.substr(0, cut1));
  joined += second.substr(cut2);
  if (joined.size() > max_out_size) joined.resize(max_out_size);
  std::memcpy(out, joined.data(), joined.size());
  return joined.size();
}
