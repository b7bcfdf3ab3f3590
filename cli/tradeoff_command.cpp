// `shadecheck tradeoff [--scene FILE]... [--json FILE] [--report DIR]`: speed against accuracy
// over the point-lit sphere and cube (docs/tradeoff.md).

#include <cstdlib>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/counting.h"
#include "cli/progress.h"
#include "cli/report_folder.h"
#include "report/atomic_file.h"
#include "report/output_dir.h"
#include "report/render.h"
#include "tradeoff/report.h"

namespace shadecheck::cli {

namespace {

struct TradeoffArgs {
  std::vector<std::string> scenes;
  std::string json;
  std::string report;
  std::vector<int> divisions;
  std::vector<int> canvases;
  std::vector<std::string> backends;
  int frames = 15;
  double timeout = 20.0;
  bool full = false;
  bool no_port = false;
  std::string cost = "wall";
  bool force = false;  // replace a --report folder that holds files shadecheck did not write
};

int run_tradeoff_command(const TradeoffArgs& args) {
  if (!report_folder_allowed(args.report, "tradeoff --report", args.force, {{"--json", args.json}}))
    return kExitUsage;
  tradeoff::SweepOptions options;
  for (const auto& s : args.scenes) options.scenes.emplace_back(s);
  if (options.scenes.empty()) options.scenes = tradeoff::default_scenes("shaders");
  if (options.scenes.empty()) {
    std::cerr
        << "shadecheck: error: no --scene given and no shaders/PointLighted*.scene.toml here\n";
    return kExitUsage;
  }
  if (args.full) {
    options.canvases = {200, 400, 800};
    options.ported_divisions = options.divisions;
  }
  if (!args.divisions.empty()) options.divisions = args.divisions;
  if (!args.canvases.empty()) options.canvases = args.canvases;
  if (!args.backends.empty()) {
    options.backends.clear();
    for (const auto& b : args.backends)
      options.backends.push_back(*tradeoff::sweep_backend_from_string(b));
  }
  options.timed_frames = args.frames;
  options.timeout_seconds = args.timeout;
  options.ported = !args.no_port;
  ProgressLine progress(wants_progress(), std::cerr);
  if (progress.enabled()) {
    options.progress = [&progress](const tradeoff::Progress& p) {
      progress.update(p.done, p.total, p.current);
    };
  }
  tradeoff::SweepResult result = tradeoff::run_sweep(options);
  progress.finish();
  const auto cost = *tradeoff::cost_metric_from_string(args.cost);
  tradeoff::mark_fronts(result.points, cost);
  tradeoff::print_points(result.points, std::cout);
  for (const auto& f : tradeoff::fit_slopes(result.points, tradeoff::ErrorMetric::Max)) {
    if (f.series.form != tradeoff::ProgramForm::Source) continue;
    std::cout << fmt::format(
        "slope of log2(max error) on log2(divisions): {:+.2f} (r2 {:.2f})  {} {} {} {} px{}\n",
        f.slope, f.r2, f.series.program, f.series.precision, to_string(f.series.backend),
        f.series.canvas,
        f.first_below_one_step > 0
            ? fmt::format("; under one step from {} divisions", f.first_below_one_step)
            : "; never under one step");
  }
  render_text(result.diagnostics, std::cerr);
  Diagnostics output;
  if (!args.json.empty())
    write_file_atomically(args.json, dump_json(tradeoff::sweep_json(result), 2) + "\n", output);
  const auto fill = [&](const std::filesystem::path& staging) {
    return tradeoff::write_report(result, staging, output, cost, page_context());
  };
  if (!args.report.empty() &&
      write_output_dir(args.report, "tradeoff --report", args.force, fill, output))
    std::cerr << "report: " << (std::filesystem::path(args.report) / "index.html").string() << "\n";
  render_text(output, std::cerr);
  std::size_t unmeasured = 0;
  for (const auto& p : result.points) unmeasured += p.measured ? 0 : 1;
  std::cerr << fmt::format(
      "{}: {} measured, {} not ({:.1f} s on {}: {:.1f} s drawing, {:.1f} s "
      "measuring)\n",
      count_of(result.points.size(), "configuration"), result.points.size() - unmeasured,
      unmeasured, result.wall_seconds, result.machine, result.drawing_seconds,
      result.measuring_seconds);
  if (result.input_error || output.has_errors()) return kExitUsage;
  return unmeasured > 0 ? kExitFindings : kExitOk;
}

}  // namespace

void add_tradeoff_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TradeoffArgs>();
  auto* cmd = app.add_subcommand("tradeoff",
                                 "Measure speed against accuracy: evaluation, tessellation, "
                                 "precision, backend, canvas, SPIR-V opt");
  cmd->add_option(
      "--scene", args->scenes,
      "Scene file (repeatable; its X / X_perFragment sibling comes with it). Default: "
      "shaders/PointLightedSphere*.scene.toml and shaders/PointLightedCube*.scene.toml");
  cmd->add_option("--json", args->json, "Write every point as JSON to this file");
  cmd->add_option("--report", args->report,
                  "Write index.md, results.json and the plots into this directory");
  cmd->add_option("--divisions", args->divisions,
                  "Sphere divisions, comma-separated (default 4,8,...,256)")
      ->delimiter(',')
      ->check(CLI::Range(2, 256));
  cmd->add_option("--canvas", args->canvases,
                  "Canvas sizes in pixels, comma-separated (default 400; --full: 200,400,800)")
      ->delimiter(',')
      ->check(CLI::Range(16, 2048));
  cmd->add_option("--backend", args->backends,
                  "Backends, comma-separated: llvmpipe, softpipe, llvmpipe-fp32 (default all)")
      ->delimiter(',')
      ->check(CLI::IsMember({"llvmpipe", "softpipe", "llvmpipe-fp32"}));
  cmd->add_option(
         "--frames", args->frames,
         "Frames timed per point, at most, after one warm-up frame; fewer past 150 ms (default 15)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--timeout", args->timeout,
                  "Seconds each point may take on a backend (default 20)")
      ->check(CLI::Range(0.5, 3600.0));
  cmd->add_option("--cost", args->cost,
                  "Which time the fronts go by: wall (the median frame; default) or cpu (its CPU "
                  "time, steadier on a "
                  "busy machine)")
      ->check(CLI::IsMember({"wall", "cpu"}));
  cmd->add_flag("--full", args->full,
                "Every canvas size (200, 400, 800) and the SPIR-V axis at every division");
  cmd->add_flag("--force", args->force,
                "Replace the --report folder even when it holds files shadecheck did not write "
                "(they are lost)");
  cmd->add_flag("--no-port", args->no_port,
                "Leave out the SPIR-V axis (ported programs, spirv-opt off and on)");
  cmd->callback([args, &exit_code] { exit_code = run_tradeoff_command(*args); });
}

}  // namespace shadecheck::cli
