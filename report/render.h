// Rendering the one diagnostic type. Each format is written here once.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "report/diagnostic.h"

namespace shadecheck {

// "path:line:column: error: message [rule-id]", one per line; parts that are unknown are left out.
// Bytes that are not valid UTF-8, and control characters but tab, are written as \xNN.
std::string format_diagnostic(const Diagnostic& d);
void render_text(const Diagnostics& diags, std::ostream& out);

// "3 files checked: 1 error, 2 warnings"
std::string summary_line(int files, const Diagnostics& diags);
std::string summary_line(int files, int errors, int warnings);

// Diagnostics' strings are valid UTF-8 (renderable()), so the document dumps with the default
// strict handler; dump_json is the net for strings that come from elsewhere.
nlohmann::json to_json(const Diagnostic& d);
// {"diagnostics": [...], "summary": {"files": N, "errors": E, "warnings": W}}
nlohmann::json to_json(const Diagnostics& diags, int files);

// `document` dumped with `indent`; a string that is not valid UTF-8 has U+FFFD for each bad byte
// instead of making dump() throw. Every document shadecheck writes goes through it.
std::string dump_json(const nlohmann::json& document, int indent = 2);

}  // namespace shadecheck
