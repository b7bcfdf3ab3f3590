#include "report/file_kind.h"

#include <system_error>

namespace shadecheck {

std::string_view file_kind(const std::filesystem::file_status& status) {
  using std::filesystem::file_type;
  switch (status.type()) {
    case file_type::regular:
      return "a regular file";
    case file_type::directory:
      return "a directory";
    case file_type::symlink:
      return "a symbolic link";
    case file_type::block:
      return "a block device";
    case file_type::character:
      return "a character device";
    case file_type::fifo:
      return "a FIFO";
    case file_type::socket:
      return "a socket";
    default:
      return "a file of an unknown kind";
  }
}

std::string not_regular_file_reason(const std::filesystem::file_status& status) {
  return "is " + std::string(file_kind(status)) +
         ", not a regular file: shadecheck reads only regular files, so that it never blocks or "
         "reads without end";
}

std::string data_file_problem(const std::filesystem::path& path, std::uintmax_t max_bytes,
                              std::string_view what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) return "does not exist";
  if (!std::filesystem::is_regular_file(status)) return not_regular_file_reason(status);
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) return "cannot read it: " + ec.message();
  if (bytes > max_bytes)
    return "is " + std::to_string(bytes) + " bytes, over the limit of " +
           std::to_string(max_bytes) + " bytes for " + std::string(what);
  return {};
}

}  // namespace shadecheck
