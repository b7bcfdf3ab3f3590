// Reading the file `shadecheck check --json FILE` writes, for the commands that take such files
// (merge, diff): a clear refusal of anything else, never an exception.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "report/diagnostic.h"

namespace shadecheck::cli {

// The parsed result file, or nullopt after an `input` diagnostic that says why it is not one.
std::optional<nlohmann::json> read_check_result(const std::string& path, Diagnostics& diags);

}  // namespace shadecheck::cli
