// What a path that is not a regular file is, for the messages that refuse it: shadecheck reads
// only regular files, because a FIFO, a socket or a device can block or never end.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace shadecheck {

// "a FIFO", "a socket", "a character device", "a block device", "a directory", "a symbolic
// link", "a regular file", or "a file of an unknown kind".
std::string_view file_kind(const std::filesystem::file_status& status);

// "is a FIFO, not a regular file: shadecheck reads only regular files, so that it never blocks
// or reads without end", for a status that is not a regular file.
std::string not_regular_file_reason(const std::filesystem::file_status& status);

// Why a data file a scene names cannot be read, before a library is given it: "does not
// exist", not_regular_file_reason(), "cannot read it: ...", or "is N bytes, over the limit of M
// bytes for a <what>"; empty when it may be read.
std::string data_file_problem(const std::filesystem::path& path, std::uintmax_t max_bytes,
                              std::string_view what);

}  // namespace shadecheck
