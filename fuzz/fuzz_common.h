// Shared by the libFuzzer targets: what every input goes through before and after the entry
// point, so that a fuzzer sees what the CLI would hand the library and renders what comes back.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "report/codequality.h"
#include "report/diagnostic.h"
#include "report/github_annotations.h"
#include "report/render.h"
#include "report/sarif.h"
#include "validator/source.h"

namespace shadecheck::fuzz {

// The CLI reads a file with load_source, which refuses empty, oversized, NUL-carrying and
// non-UTF-8 text before any parsing; the library's other entry points may assume that, so the
// fuzzers apply the same gate (validator::check_source_text) and skip what it refuses.
inline bool usable_source(const std::uint8_t* data, std::size_t size, std::string& text) {
  text.assign(reinterpret_cast<const char*>(data), size);
  Diagnostics refused;
  return validator::check_source_text("fuzz", text, refused);
}

// Every diagnostic is rendered in every format the CLI writes (text, JSON, SARIF, Code Quality,
// GitHub workflow commands), the documents dumped with nlohmann::json's strict handler, which
// throws on invalid UTF-8, so a message that breaks a renderer is found too. With
// SHADECHECK_FUZZ_PRINT set, the text goes to stderr (to see what a seed reaches).
inline void render_all(const Diagnostics& diags) {
  std::ostringstream text;
  render_text(diags, text);
  const std::string json = to_json(diags, 1).dump();
  const std::string sarif = to_sarif(diags, "fuzz").dump();
  const std::string quality = to_codequality(diags).dump();
  const std::string annotations = github_annotations(diags);
  if (std::getenv("SHADECHECK_FUZZ_PRINT") != nullptr) {
    std::cerr << text.str() << json.size() << " bytes of JSON, " << sarif.size() << " of SARIF, "
              << quality.size() << " of Code Quality, " << annotations.size()
              << " of annotations\n";
  }
}

}  // namespace shadecheck::fuzz
