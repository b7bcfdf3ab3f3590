#include "tradeoff/sweep.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "check/backend_rasterizer.h"
#include "check/conformance.h"
#include "reference/analytic_sphere.h"
#include "runner/isolated_run.h"
#include "tradeoff/measure.h"
#include "tradeoff/pareto.h"
#include "tradeoff/programs.h"

namespace shadecheck::tradeoff {

namespace {

using Clock = std::chrono::steady_clock;

// One configuration, ready to draw.
struct Job {
  Configuration config;
  std::size_t program = 0;  // into the loaded programs
  check::ProgramPlan plan;
  std::string declared_precision;
};

// A chunk of jobs one child draws: one make_backend for all of them, and few enough frames
// held at once (each is width x height x 16 bytes until it is measured).
constexpr std::size_t kJobsPerChild = 24;
constexpr std::size_t kFrameBytesPerChunk = std::size_t{160} << 20;

std::optional<Job> make_job(const Configuration& config, std::size_t program_index,
                            const detail::LoadedProgram& program, const detail::ProgramText& text,
                            int timed_frames, double timing_budget_ms, Diagnostics& diags) {
  scene::Scene s = program.scene;
  s.width = s.height = config.canvas;
  if (config.geometry == scene::Shape::Sphere) s.geometry.divisions = config.divisions;
  auto plan = check::plan_program(s, text.interface, text.vertex, text.fragment, diags);
  if (!plan) return std::nullopt;
  Job job{config, program_index, std::move(*plan), text.declared_precision};
  auto& request = job.plan.request;
  request.clear_color[3] = check::kCoverageSentinelAlpha;  // coverage is read off alpha
  request.timed_frames = std::max(timed_frames - 1, 0);    // frame_ms is one of the samples
  request.timing_budget_ms = timing_budget_ms;
  return job;
}

// The exact pictures, computed once per program, canvas and (for the cube, whose reference
// reproduces the backend's coverage) rasterizer.
class References {
 public:
  const reference::ReferenceImage& get(const Job& job, const runner::BackendInfo& info) {
    const auto& s = job.plan.scene;
    const bool sphere = s.geometry.shape == scene::Shape::Sphere;
    const auto raster = check::backend_rasterizer(info, s);
    const auto key = std::make_tuple(
        job.program, job.config.canvas,
        sphere ? -1 : static_cast<int>(raster.coverage) * 100 + raster.subpixel_bits);
    auto it = images_.find(key);
    if (it != images_.end()) return it->second;
    const auto host = reference::host_matrices(s);
    if (sphere) return images_[key] = reference::analytic_sphere(s, host, s.width, s.height);
    scene::Scene lit = s;  // the exact answer both programs approximate: per-fragment, in double
    lit.model.evaluation = scene::Evaluation::PerFragment;
    reference::EvaluationOptions options;
    options.raster = raster;
    return images_[key] = reference::evaluate(lit, job.plan.request.mesh, host, options);
  }

 private:
  std::map<std::tuple<std::size_t, int, int>, reference::ReferenceImage> images_;
};

std::string first_error(const Diagnostics& diags) {
  for (const auto& d : diags.items())
    if (d.severity == Severity::Error) return d.message;
  return "no diagnostic";
}

bool is_port(ProgramForm form) { return form != ProgramForm::Source; }

}  // namespace

std::optional<runner::DrawRequest> plan_draw(const std::filesystem::path& scene_file,
                                             const Configuration& config, Diagnostics& diags) {
  for (const auto& program : detail::load_programs({scene_file}, diags)) {
    if (program.scene.path != scene_file) continue;  // the sibling came along
    const auto text = detail::program_text(program, config.precision, config.form, diags);
    if (!text) return std::nullopt;
    Configuration c = config;
    c.geometry = program.scene.geometry.shape;
    auto job = make_job(c, 0, program, *text, 0, 0.0, diags);
    if (!job) return std::nullopt;
    return std::move(job->plan.request);
  }
  if (!diags.has_errors())
    diags.error(scene_file.string(), 0, 0, "input", "the scene could not be loaded");
  return std::nullopt;
}

SweepResult run_sweep(const SweepOptions& options) {
  const auto start = Clock::now();
  SweepResult result;
  result.machine = describe_machine();
  const auto programs = detail::load_programs(options.scenes, result.diagnostics);
  if (result.diagnostics.has_errors() || programs.empty()) {
    if (programs.empty()) result.diagnostics.error("", 0, 0, "input", "no scene to sweep");
    result.input_error = true;
    if (programs.empty()) return result;
  }

  // Every configuration, backends outermost so that one child draws a run of them.
  std::vector<Job> jobs;
  struct Text {
    bool made = false;
    std::optional<detail::ProgramText> text;  // nothing when it could not be made
  };
  std::map<std::tuple<std::size_t, std::string, ProgramForm>, Text> texts;
  std::vector<Point> failed_to_prepare;
  for (SweepBackend backend : options.backends)
    for (int canvas : options.canvases)
      for (std::size_t p = 0; p < programs.size(); ++p) {
        const auto& program = programs[p];
        const bool sphere = program.scene.geometry.shape == scene::Shape::Sphere;
        const bool per_fragment = program.scene.model.evaluation == scene::Evaluation::PerFragment;
        const std::vector<int> divisions = sphere ? options.divisions : std::vector<int>{0};
        const std::vector<std::string> precisions =
            per_fragment ? options.precisions
                         : std::vector<std::string>{program.declared_precision};
        for (int d : divisions)
          for (const auto& precision : precisions)
            for (ProgramForm form :
                 {ProgramForm::Source, ProgramForm::PortedO0, ProgramForm::PortedO}) {
              const bool ported_here =
                  options.ported && (!sphere || std::count(options.ported_divisions.begin(),
                                                           options.ported_divisions.end(), d));
              if (is_port(form) && !ported_here) continue;
              Configuration c{program.study,
                              program.scene.name,
                              program.scene.path.string(),
                              program.scene.geometry.shape,
                              program.scene.model.evaluation,
                              precision,
                              backend,
                              d,
                              canvas,
                              form};
              auto& [made_once, text] = texts[{p, precision, form}];
              if (!made_once) {
                made_once = true;
                Diagnostics made;
                text = detail::program_text(program, precision, form, made);
                if (!text) {
                  // A port the port library cannot make is that point's failure, not bad input.
                  if (!is_port(form)) result.input_error = true;
                  for (auto& diag : made.items()) {
                    if (is_port(form) && diag.severity == Severity::Error)
                      diag.severity = Severity::Warning;
                    result.diagnostics.add(diag);
                  }
                }
              }
              if (!text) {
                Point point;
                point.config = c;
                point.failure = "the program could not be prepared in this form";
                failed_to_prepare.push_back(std::move(point));
                continue;
              }
              if (auto job = make_job(c, p, program, *text, options.timed_frames,
                                      options.timing_budget_ms, result.diagnostics)) {
                jobs.push_back(std::move(*job));
              } else {
                result.input_error = true;
              }
            }
      }

  const std::size_t total = jobs.size();
  const auto report = [&](std::string current) {
    if (!options.progress) return;
    options.progress({result.points.size(), total,
                      std::chrono::duration<double>(Clock::now() - start).count(),
                      std::move(current)});
  };
  References references;
  check::ReferenceBuffers buffers;
  buffers.keep_images = false;  // a point keeps its verdict only
  std::size_t next = 0;
  while (next < jobs.size()) {
    // A chunk: same backend and canvas, bounded in count and in frame memory.
    std::size_t end = next;
    std::size_t bytes = 0;
    while (end < jobs.size() && end - next < kJobsPerChild &&
           jobs[end].config.backend == jobs[next].config.backend &&
           jobs[end].config.canvas == jobs[next].config.canvas && bytes < kFrameBytesPerChunk) {
      bytes += static_cast<std::size_t>(jobs[end].config.canvas) *
               static_cast<std::size_t>(jobs[end].config.canvas) * 16;
      ++end;
    }
    const SweepBackend backend = jobs[next].config.backend;
    report(fmt::format("{} at {} px: drawing configurations {} to {}", to_string(backend),
                       jobs[next].config.canvas, next + 1, end));
    std::vector<runner::DrawRequest> requests;
    for (std::size_t i = next; i < end; ++i) requests.push_back(jobs[i].plan.request);
    runner::IsolationLimits limits;
    limits.timeout_seconds = options.timeout_seconds;
    limits.requests_per_child = requests.size();
    runner::ChildEnvironment environment;
    if (backend == SweepBackend::LlvmpipeFp32)
      environment.emplace_back("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1");
    const auto kind = backend == SweepBackend::Softpipe ? runner::BackendKind::Softpipe
                                                        : runner::BackendKind::Llvmpipe;
    const auto drawing = Clock::now();
    auto outcomes = runner::run_isolated(kind, requests, limits, environment);
    const auto measuring = Clock::now();
    result.drawing_seconds += std::chrono::duration<double>(measuring - drawing).count();
    requests.clear();
    for (std::size_t k = 0; k < outcomes.size(); ++k) {
      const Job& job = jobs[next + k];
      auto& outcome = outcomes[k];
      Point point;
      point.config = job.config;
      const auto& mesh = job.plan.request.mesh;
      point.vertices = mesh.positions.size();
      point.triangles = mesh.indices.size() / 3;
      if (outcome.status != runner::RunStatus::Ok || !outcome.frame || !outcome.info) {
        point.failure = fmt::format("{}: {}", runner::to_string(outcome.status),
                                    first_error(outcome.diagnostics));
        result.points.push_back(std::move(point));
        continue;
      }
      const auto& frame = *outcome.frame;
      const auto& info = *outcome.info;
      if (std::none_of(result.backends.begin(), result.backends.end(),
                       [&](const BackendSeen& b) { return b.backend == backend; }))
        result.backends.push_back({backend, info});
      point.measured = true;
      point.timing = frame_timing(frame);
      point.fragments = covered_pixels(frame);
      point.error = frame_error(frame, references.get(job, info));
      if (options.judge) {
        check::ProgramRun run;
        check::judge_frame(job.plan, frame, info, job.declared_precision, run, buffers);
        point.verdict = std::string(check::to_string(run.judgement.verdict));
      }
      outcome.frame.reset();  // the frame's memory goes back before the next is measured
      result.points.push_back(std::move(point));
      report(describe(job.config));
    }
    result.measuring_seconds += std::chrono::duration<double>(Clock::now() - measuring).count();
    next = end;
  }
  for (auto& p : failed_to_prepare) result.points.push_back(std::move(p));
  mark_fronts(result.points);
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace shadecheck::tradeoff
