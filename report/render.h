// Rendering the one diagnostic type. Each format is written here once.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "report/diagnostic.h"

namespace shadecheck {

// "path:line:column: error: message [rule-id]", one per line; parts that are unknown are left out.
std::string format_diagnostic(const Diagnostic& d);
void render_text(const Diagnostics& diags, std::ostream& out);

// "3 files checked: 1 error, 2 warnings"
std::string summary_line(int files, const Diagnostics& diags);
std::string summary_line(int files, int errors, int warnings);

nlohmann::json to_json(const Diagnostic& d);
// {"diagnostics": [...], "summary": {"files": N, "errors": E, "warnings": W}}
nlohmann::json to_json(const Diagnostics& diags, int files);

}  // namespace shadecheck
