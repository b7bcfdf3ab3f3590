// What the commands that write a report folder (check, tradeoff, extremes --report) share:
// the refusal before any work of a folder they may not replace, and of a --json or --junit
// file inside it, which the folder's swap would take away (report/output_dir.h).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "report/html_page.h"

namespace shadecheck::cli {

// True when `report` is empty or may be replaced by `command` (with --force: `force`), and no
// file of `files` (option, path) lies inside it; otherwise prints why and returns false.
bool report_folder_allowed(const std::string& report, std::string_view command, bool force,
                           const std::vector<std::pair<std::string_view, std::string>>& files);

// The index.html's context: this process's command line, quoted as a shell would take it back,
// and shadecheck's version.
PageContext page_context();

}  // namespace shadecheck::cli
