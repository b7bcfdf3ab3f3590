// The conformance report: JSON for machines, Markdown with images for people.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "check/conformance.h"
#include "report/html_page.h"

namespace shadecheck::check {

// {"results": [...], "summary": {...}, "diagnostics": [...], "runs_on": [...]}; docs/check.md
// documents every field.
nlohmann::json check_json(const CheckResult& result);

// index.md, index.html (check/report_html.h), results.json and per program and backend the
// backend's image, the reference's, an error heatmap and the pixel data, into the existing folder
// `dir`: the staging folder that write_output_dir
// (report/output_dir.h) then swaps in whole, so the report appears whole or not at all.
bool write_report(const CheckResult& result, const std::filesystem::path& dir, Diagnostics& diags,
                  const PageContext& context = {});

// "llvmpipe" / "softpipe" / "egl" and a program name as a file-name stem.
std::string image_stem(const ProgramRun& run);

// Whether the run has images in the report: held, or written by write_run_files.
bool has_report_images(const ProgramRun& run);
// The error heatmap's white: the worst finite error, so that the error's structure shows
// whatever its size.
double heatmap_scale(const ProgramRun& run);
// A run's files of the report (its three images and its pixel data) written into `dir`, the
// report's staging folder, and its pixel data released: what write_report writes for a run that
// still holds it. Safe to call for different runs from different threads.
void write_run_files(ProgramRun& run, const std::filesystem::path& dir, Diagnostics& diags);

}  // namespace shadecheck::check
