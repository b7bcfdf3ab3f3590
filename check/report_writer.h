// The conformance report: JSON for machines, Markdown with images for people.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "check/conformance.h"

namespace shadecheck::check {

// {"results": [...], "summary": {...}, "diagnostics": [...], "runs_on": [...]}; docs/check.md
// documents every field.
nlohmann::json check_json(const CheckResult& result);

// index.md, results.json and per program and backend the backend's image, the reference's and
// an error heatmap, into the existing folder `dir`: the staging folder that write_output_dir
// (report/output_dir.h) then swaps in whole, so the report appears whole or not at all.
bool write_report(const CheckResult& result, const std::filesystem::path& dir, Diagnostics& diags);

// "llvmpipe" / "softpipe" / "egl" and a program name as a file-name stem.
std::string image_stem(const ProgramRun& run);

}  // namespace shadecheck::check
