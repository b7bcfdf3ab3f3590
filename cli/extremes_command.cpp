// `shadecheck extremes [DIR]`: the extremes catalogue on the backends and the reference, one
// verdict per case (docs/extremes.md).
#include <iostream>
#include <map>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/counting.h"
#include "cli/report_folder.h"
#include "extremes/study.h"
#include "report/atomic_file.h"
#include "report/output_dir.h"
#include "report/render.h"

namespace shadecheck::cli {

namespace {

struct ExtremesArgs {
  std::string dir = "shaders/extremes";
  std::string backend = "all";
  std::string json;
  std::string report;
  double timeout = 0.0;  // 0: each program's limit grows with its canvas and mesh (check/plan.h)
  bool force = false;    // replace a --report folder that holds files shadecheck did not write
};

void print_cases(const extremes::StudyResult& result) {
  for (const auto& c : result.cases) {
    std::string figures;
    for (const auto& b : c.original.backends) {
      figures += b.ran
                     ? fmt::format("  {} {:.2e}", runner::to_string(b.backend), b.census.max_error)
                     : fmt::format("  {} did not run", runner::to_string(b.backend));
    }
    std::cerr << fmt::format("{:<30} {:<19}{}\n", c.spec.name, to_string(c.verdict), figures);
    std::cerr << "    " << c.reason << "\n";
    if (!c.robust_summary.empty()) std::cerr << "    " << c.robust_summary << "\n";
  }
}

int run_extremes_command(const ExtremesArgs& args) {
  if (!report_folder_allowed(args.report, "extremes --report", args.force, {{"--json", args.json}}))
    return kExitUsage;
  extremes::StudyResult result;
  const auto catalogue = extremes::read_catalogue(args.dir, result.diagnostics);
  if (!catalogue) {
    render_text(result.diagnostics, std::cerr);
    return kExitUsage;
  }
  extremes::StudyOptions options;
  if (args.backend == "llvmpipe") options.backends = {runner::BackendKind::Llvmpipe};
  if (args.backend == "softpipe") options.backends = {runner::BackendKind::Softpipe};
  options.timeout_seconds = args.timeout;
  Diagnostics catalogue_diags = std::move(result.diagnostics);
  result = extremes::run_study(*catalogue, options);
  result.diagnostics.append(catalogue_diags);
  print_cases(result);
  render_text(result.diagnostics, std::cerr);
  Diagnostics output;
  if (!args.json.empty())
    write_file_atomically(args.json, dump_json(extremes::study_json(result), 2) + "\n", output);
  const auto fill = [&](const std::filesystem::path& staging) {
    return extremes::write_study_report(result, staging, output, page_context());
  };
  if (!args.report.empty() &&
      write_output_dir(args.report, "extremes --report", args.force, fill, output)) {
    std::cerr << "report: " << (std::filesystem::path(args.report) / "index.html").string() << "\n";
  }
  render_text(output, std::cerr);
  std::size_t not_run = 0;
  std::map<std::string, int> counts;
  for (const auto& c : result.cases) {
    ++counts[std::string(to_string(c.verdict))];
    bool ran = c.original.prepared && !c.original.backends.empty();
    for (const auto& b : c.original.backends) ran = ran && b.ran;
    not_run += ran ? 0 : 1;
  }
  std::cerr << fmt::format(
      "{}: {} conform, {} undefined, {}, {} reference-unstable; {} did not run "
      "({:.2f} s)\n",
      count_of(result.cases.size(), "case"), counts["conforms"], counts["undefined"],
      count_of(static_cast<std::size_t>(counts["finding"]), "finding"),
      counts["reference-unstable"], not_run, result.wall_seconds);
  // The verdicts are the study's results, whatever they are; a case that could not run, a
  // catalogue entry left out or an output not written is what the exit code reports.
  if (output.has_errors() || catalogue_diags.has_errors() || result.cases.empty())
    return kExitUsage;
  return not_run > 0 ? kExitFindings : kExitOk;
}

}  // namespace

void add_extremes_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ExtremesArgs>();
  auto* cmd = app.add_subcommand(
      "extremes", "Run the catalogue of extreme scenes on the backends and the reference");
  cmd->add_option("dir", args->dir,
                  "The catalogue: a catalogue.toml or its folder (default: shaders/extremes)");
  cmd->add_option("--backend", args->backend, "llvmpipe, softpipe, or all (both; default)")
      ->check(CLI::IsMember({"llvmpipe", "softpipe", "all"}));
  cmd->add_option("--json", args->json, "Write the cases and their verdicts as JSON to this file");
  cmd->add_option("--report", args->report,
                  "Write the Markdown report with images into this directory");
  cmd->add_option("--timeout", args->timeout,
                  "Seconds each program may run on a backend (default: 5 plus 3 per million pixels "
                  "and 40 per "
                  "million vertices)")
      ->check(CLI::Range(0.001, 3600.0));
  cmd->add_flag("--force", args->force,
                "Replace the --report folder even when it holds files shadecheck did not write "
                "(they are lost)");
  cmd->callback([args, &exit_code] { exit_code = run_extremes_command(*args); });
}

}  // namespace shadecheck::cli
