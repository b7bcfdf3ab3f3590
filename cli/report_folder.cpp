#include "cli/report_folder.h"

#include <iostream>

#include <fmt/format.h>

#include "report/output_dir.h"
#include "report/render.h"

namespace shadecheck::cli {

bool report_folder_allowed(const std::string& report, std::string_view command, bool force,
                           const std::vector<std::pair<std::string_view, std::string>>& files) {
  if (report.empty()) return true;
  Diagnostics output;
  for (const auto& [option, file] : files) {
    if (file.empty() || !is_inside(file, report)) continue;
    output.error(
        file, 0, 0, "usage",
        fmt::format(
            "{} names a file inside the --report folder, which the report replaces whole; name a "
            "file outside it (the report holds its own results.json)",
            option));
  }
  may_replace_output_dir(report, command, force, output);
  render_text(output, std::cerr);
  return !output.has_errors();
}

}  // namespace shadecheck::cli
