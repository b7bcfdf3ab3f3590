// Every output file is written whole or not at all: to a temporary beside it, then renamed.
#pragma once

#include <filesystem>
#include <string_view>

#include "report/diagnostic.h"

namespace shadecheck {

// Writes `bytes` to `path` atomically. On failure nothing is left at `path` (an earlier file
// there stays intact) and an error with rule "output" is added.
bool write_file_atomically(const std::filesystem::path& path, std::string_view bytes,
                           Diagnostics& diags);

}  // namespace shadecheck
