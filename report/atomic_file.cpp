#include "report/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace shadecheck {

bool write_file_atomically(const std::filesystem::path& path, std::string_view bytes,
                           Diagnostics& diags) {
  const std::filesystem::path dir =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string temp = (dir / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    diags.error(path.string(), 0, 0, "output",
                fmt::format("cannot create a file here: {}", std::strerror(errno)));
    return false;
  }
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(temp.c_str());
      diags.error(path.string(), 0, 0, "output",
                  fmt::format("write failed: {}", std::strerror(err)));
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  // Permissions like an ordinary new file (mkstemp makes it 0600).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::fsync(fd) != 0 || ::close(fd) != 0 || ::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    diags.error(path.string(), 0, 0, "output", fmt::format("cannot write: {}", std::strerror(err)));
    return false;
  }
  return true;
}

}  // namespace shadecheck
