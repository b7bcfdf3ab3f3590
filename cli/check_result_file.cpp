#include "cli/check_result_file.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

namespace shadecheck::cli {

namespace {

using nlohmann::json;

// A check's results file is megabytes at most; a much larger one is not one.
constexpr std::uintmax_t kMaxInputBytes = 512ull << 20;

// Why `j` is not a check result file, or nothing when it is one.
std::optional<std::string> shape_problem(const json& j) {
  if (!j.is_object()) return "the top level is not an object";
  if (!j.contains("results") || !j["results"].is_array()) return "no \"results\" array";
  if (!j.contains("summary") || !j["summary"].is_object()) return "no \"summary\" object";
  if (!j.contains("diagnostics") || !j["diagnostics"].is_array()) return "no \"diagnostics\" array";
  for (std::size_t i = 0; i < j["results"].size(); ++i) {
    const json& r = j["results"][i];
    for (const char* key : {"program", "backend", "verdict"}) {
      if (!r.is_object() || !r.contains(key) || !r[key].is_string())
        return fmt::format("results[{}] has no \"{}\" string", i, key);
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<json> read_check_result(const std::string& path, Diagnostics& diags) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    diags.error(path, 0, 0, "input", "no such file");
    return std::nullopt;
  }
  if (std::filesystem::file_size(path, ec) > kMaxInputBytes) {
    diags.error(path, 0, 0, "input",
                fmt::format("larger than {} MiB: not a check result file", kMaxInputBytes >> 20));
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    diags.error(path, 0, 0, "input",
                "not JSON: expected the file `shadecheck check --json FILE` writes");
    return std::nullopt;
  }
  if (auto problem = shape_problem(j)) {
    diags.error(path, 0, 0, "input",
                fmt::format("not a `shadecheck check --json` result file: {}", *problem));
    return std::nullopt;
  }
  return j;
}

}  // namespace shadecheck::cli
