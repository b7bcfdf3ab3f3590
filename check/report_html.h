// The check's index.html (report/html_page.h) and the parts of it that the extremes study's page
// shares: a run's section with its three images, and its pixel data for the inspector.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "check/conformance.h"
#include "report/html_page.h"

namespace shadecheck::check {

// The run as page.js draws it: `id` names its images (ID.backend.png, ID.reference.png,
// ID.error.png) and its pixel script (ID.pixels.js); `paragraphs` are its text.
nlohmann::json run_view(const ProgramRun& run, const std::string& id, const std::string& title,
                        const std::string& verdict, const nlohmann::json& paragraphs);

// ID.pixels.js: the backend's and the exact RGBA and the error, float32 planes as base64 handed
// to page.js by a script element (a page opened from disk may not fetch() its files).
void write_run_pixels(const ProgramRun& run, const std::string& id,
                      const std::filesystem::path& dir, Diagnostics& diags);

// The backend's line of the context table: what it is and the precision it was measured at.
nlohmann::json backend_facts(const runner::BackendInfo& info);

// What a run's verdict reads as in every report: the baseline's word where it gave one.
std::string shown_verdict(const ProgramRun& run);

// index.html and the runs' pixel scripts, beside write_report's index.md.
void write_html_report(const CheckResult& result, const std::filesystem::path& dir,
                       const PageContext& context, Diagnostics& diags);

}  // namespace shadecheck::check
