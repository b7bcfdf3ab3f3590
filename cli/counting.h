// Counts as people write them: "1 program", "2 programs".
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace shadecheck::cli {

// `n` and the noun, in the plural unless n is 1; `plural` where adding "s" is not it.
inline std::string count_of(std::size_t n, std::string_view noun, std::string_view plural = {}) {
  std::string out = std::to_string(n) + " ";
  if (n == 1) return out.append(noun);
  if (!plural.empty()) return out.append(plural);
  return out.append(noun).append("s");
}

}  // namespace shadecheck::cli
