// A folder of the fuzzer process's own, for the targets whose entry point reads a path: in
// /dev/shm where there is one (no disk writes at thousands of inputs a second), removed when
// the process exits.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace shadecheck::fuzz {

inline std::filesystem::path make_private_dir(std::string_view target) {
  static std::filesystem::path dir;
  const std::filesystem::path shm("/dev/shm");
  std::error_code ec;
  const auto base =
      std::filesystem::is_directory(shm, ec) ? shm : std::filesystem::temp_directory_path();
  dir = base / ("shadecheck-fuzz-" + std::string(target) + "-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::atexit([] {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  });
  return dir;
}

}  // namespace shadecheck::fuzz
