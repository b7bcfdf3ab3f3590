// `shadecheck diff OLD.json NEW.json`: what changed between two `check --json` results, run by
// run, regressions first; exit 1 on a regression, so that a pull request's check can be held to
// its base branch's.
#include <iostream>
#include <memory>
#include <string>

#include "check/run_diff.h"
#include "cli/check_result_file.h"
#include "cli/commands.h"
#include "report/render.h"

namespace shadecheck::cli {

namespace {

struct DiffArgs {
  std::string old_file;
  std::string new_file;
  std::string format = "text";
  double threshold = 0.5;
};

int run_diff(const DiffArgs& args) {
  Diagnostics diags;
  const auto old_result = read_check_result(args.old_file, diags);
  const auto new_result = read_check_result(args.new_file, diags);
  if (!old_result || !new_result) {
    render_text(diags, std::cerr);
    return kExitUsage;
  }
  const check::RunDiff diff =
      check::diff_results(*old_result, *new_result, check::DiffOptions{args.threshold});
  if (args.format == "json")
    std::cout << check::diff_json(diff).dump(2) << "\n";
  else if (args.format == "markdown")
    std::cout << check::diff_markdown(diff);
  else if (args.format == "html")
    std::cout << check::diff_html(diff);
  else
    std::cout << check::diff_text(diff);
  return diff.has_regression() ? kExitFindings : kExitOk;
}

}  // namespace

void add_diff_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<DiffArgs>();
  auto* cmd = app.add_subcommand(
      "diff", "Compare two `check --json` results run by run; exit 1 on a regression");
  cmd->add_option("old", args->old_file, "The earlier result (e.g. the base branch's)")->required();
  cmd->add_option("new", args->new_file, "The later result (e.g. the pull request's)")->required();
  cmd->add_option("--format", args->format, "Output format")
      ->check(CLI::IsMember({"text", "json", "markdown", "html"}))
      ->capture_default_str();
  cmd->add_option("--threshold", args->threshold,
                  "A run's error or bound has moved when one value exceeds the other by this "
                  "fraction of it")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([args, &exit_code] { exit_code = run_diff(*args); });
}

}  // namespace shadecheck::cli
