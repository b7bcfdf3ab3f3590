#include "isolation/worker_protocol.h"

#include <sys/mman.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <stdexcept>

#include <fmt/format.h>

namespace shadecheck::isolation {

void append_message(std::string& out, std::string_view bytes) {
  const std::uint64_t size = bytes.size();
  out.append(reinterpret_cast<const char*>(&size), sizeof size);
  out.append(bytes);
}

bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    // MSG_NOSIGNAL: a peer that died gives EPIPE here rather than a SIGPIPE for the process.
    const ssize_t n = ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

bool take_message(const std::string& buffer, std::size_t& used, std::string& out) {
  std::uint64_t size = 0;
  if (buffer.size() - used < sizeof size) return false;
  std::memcpy(&size, buffer.data() + used, sizeof size);
  if (buffer.size() - used - sizeof size < size) return false;
  out.assign(buffer, used + sizeof size, size);
  used += sizeof size + size;
  return true;
}

bool read_some(int fd, std::string& buffer) {
  char chunk[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buffer.append(chunk, static_cast<std::size_t>(n));
    return true;
  }
}

void append_job(std::string& out, std::uint64_t seq, bool ends_batch, std::string_view job) {
  const std::uint64_t size = kJobWord + job.size();
  const std::uint64_t word = seq << 1 | (ends_batch ? 1 : 0);
  out.append(reinterpret_cast<const char*>(&size), sizeof size);
  out.append(reinterpret_cast<const char*>(&word), sizeof word);
  out.append(job);
}

Progress* map_progress() {
  void* page =
      ::mmap(nullptr, sizeof(Progress), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (page == MAP_FAILED) {
    throw std::runtime_error(
        fmt::format("cannot map a worker's progress page: {}", std::strerror(errno)));
  }
  return new (page) Progress;
}

void unmap_progress(Progress* progress) {
  if (progress != nullptr) ::munmap(progress, sizeof(Progress));
}

}  // namespace shadecheck::isolation
