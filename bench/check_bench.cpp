// check_bench: for each chapter program on each backend, what the backend's rendering of a frame
// costs (clear + draw + glFinish, steady state) against what the reference and the comparison of
// that frame cost (check::judge_frame: reference_ms + compare_ms), measured side by side in one
// process per backend. A round (--rounds N of them) is one draw of a program and one judgement of
// its frame, so the two sides' samples alternate. See bench/README.md.
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "check/conformance.h"
#include "reference/tolerance.h"
#include "extremes/host_change.h"
#include "runner/backend.h"
#include "scene/scene_reader.h"

namespace {

using namespace shadecheck;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double wall_ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// The plain path the one pass must agree with, for comparison: the exact and modelled
// images (the model on a second thread), the bound image, then compare_frame over the three.
double image_path_ms(const extremes::PreparedProgram& p, const runner::FrameResult& frame,
                     const check::ProgramRun& run, const runner::BackendInfo& info) {
  using reference::PrecisionModel;
  const auto& s = p.plan.scene;
  const auto start = std::chrono::steady_clock::now();
  const auto host = reference::host_matrices(s);
  reference::EvaluationOptions exact_options;
  exact_options.raster = info.renderer.find("softpipe") != std::string::npos
                             ? reference::softpipe_rasterizer(s.width, s.height)
                             : reference::llvmpipe_rasterizer(s.width, s.height);
  reference::EvaluationOptions model_options = exact_options;
  model_options.vertex_precision = PrecisionModel::Fp32;
  model_options.fragment_precision = run.fragment_model;
  static reference::Evaluator exact_evaluator, model_evaluator;
  static reference::ToleranceImage bounds;
  const reference::ReferenceImage* model = nullptr;
  std::thread model_thread(
      [&] { model = &model_evaluator.evaluate(s, p.plan.request.mesh, host, model_options); });
  const auto& exact = exact_evaluator.evaluate(s, p.plan.request.mesh, host, exact_options);
  reference::ToleranceOptions tol;
  tol.vertex = {PrecisionModel::Fp32, reference::DeclaredPrecision::Highp};
  tol.fragment = {run.fragment_model, reference::DeclaredPrecision::Mediump};
  reference::tolerance(s, p.plan.request.mesh, host, exact, tol, bounds);
  model_thread.join();
  const auto vertex_bounds = reference::vertex_tolerance(s, p.plan.request.mesh, host, exact, tol);
  const bool per_fragment = s.model.evaluation == scene::Evaluation::PerFragment;
  const auto c = check::compare_frame(frame, exact, *model, bounds, per_fragment, &vertex_bounds);
  if (c.pixels_compared != run.comparison.pixels_compared ||
      c.pixels.max_abs != run.comparison.pixels.max_abs)
    std::fprintf(stderr, "%s: the image path's figures differ from the pass's\n", s.name.c_str());
  return wall_ms_since(start);
}

struct Options {
  std::filesystem::path dir = SHADECHECK_SOURCE_DIR "/shaders";
  int rounds = 15;
  int frames_per_draw = 3;  // steady frames timed per draw call (each call compiles the program)
  std::vector<runner::BackendKind> backends{runner::BackendKind::Llvmpipe,
                                            runner::BackendKind::Softpipe};
  bool image_path = false;
  int steady_judges = 3;  // per round, after the measured one
  // Instead of the rounds: one frame judged this many times back to back, the medians printed
  // (the measure of a change to the pass: two builds run in turn, see bench/README.md).
  int warm_loop = 0;
  // The pass also writes the report's images (the reference and the error), as `check --report`
  // has it do; without a report, `check` leaves them out.
  bool report_images = true;
};

// One backend, every program: runs in its own process (a process gets one OSMesa driver).
int bench_backend(runner::BackendKind kind, const std::vector<extremes::PreparedProgram>& programs,
                  const Options& o) {
  Diagnostics diags;
  auto backend = runner::make_backend(kind, diags);
  if (!backend) {
    std::fprintf(stderr, "%s: no context\n", std::string(runner::to_string(kind)).c_str());
    return 1;
  }
  check::ReferenceBuffers buffers;
  buffers.keep_images = o.report_images;
  int failures = 0;
  for (const auto& p : programs) {
    runner::DrawRequest request = p.plan.request;
    request.timed_frames = o.frames_per_draw;
    std::vector<double> frame_ms, judge_ms, setup_ms, pass_ms, first_ms, frame_cpu, judge_cpu,
        image_ms, steady_ms;
    std::string verdict;
    // One run for every round, as the check keeps its buffers: its vectors keep their memory, so
    // the CPU time below is judge_frame's work, not fresh pages for the report's images.
    check::ProgramRun run;
    for (int round = -1; round < o.rounds; ++round) {  // round -1 warms both up
      Diagnostics d;
      const auto frame = backend->draw(request, d);
      if (!frame) {
        std::fprintf(stderr, "%s: %s\n", p.plan.scene.name.c_str(),
                     d.items().empty() ? "draw failed" : d.items()[0].message.c_str());
        ++failures;
        break;
      }
      const double cpu_start = cpu_ms();
      check::judge_frame(p.plan, *frame, backend->info(), p.declared_fragment_precision, run,
                         buffers);
      const double judge_cpu_ms = cpu_ms() - cpu_start;
      verdict = std::string(check::to_string(run.judgement.verdict));
      if (round < 0 && o.warm_loop > 0) {
        std::vector<double> wall, cpu;
        for (int i = 0; i < o.warm_loop; ++i) {
          const double c0 = cpu_ms();
          check::judge_frame(p.plan, *frame, backend->info(), p.declared_fragment_precision, run,
                             buffers);
          cpu.push_back(cpu_ms() - c0);
          wall.push_back(run.reference_ms + run.compare_ms);
        }
        std::printf("warm-loop %s wall %.4f cpu %.4f\n", p.plan.scene.name.c_str(), median(wall),
                    median(cpu));
        std::fflush(stdout);
        break;
      }
      if (round < 0) continue;
      first_ms.push_back(frame->first_frame_ms);
      frame_ms.push_back(frame->frame_ms);
      for (double t : frame->frame_times_ms) frame_ms.push_back(t);
      for (double t : frame->frame_cpu_times_ms) frame_cpu.push_back(t);
      judge_cpu.push_back(judge_cpu_ms);
      // The same frame judged again at once, as the backend's steady frames are drawn: its
      // threads awake and its caches warm (the figures above are the check's case: the judge
      // right after a draw and a readback).
      for (int again = 0; again < o.steady_judges; ++again) {
        check::judge_frame(p.plan, *frame, backend->info(), p.declared_fragment_precision, run,
                           buffers);
        steady_ms.push_back(run.reference_ms + run.compare_ms);
      }
      if (o.image_path) image_ms.push_back(image_path_ms(p, *frame, run, backend->info()));
      judge_ms.push_back(run.reference_ms + run.compare_ms);
      setup_ms.push_back(run.reference_setup_ms);
      pass_ms.push_back(run.reference_pass_ms);
    }
    if (frame_ms.empty()) continue;
    const double f = median(frame_ms), j = median(judge_ms);
    const double fc = median(frame_cpu), jc = median(judge_cpu);
    const double steady = median(steady_ms);
    std::printf(
        "%-30s %-8s %-6s %7.2f %7.2f %8.2f %6.2f %6.2f %6.2f | %7.2f %8.2f %6.2f | %7.2f %6.2f | "
        "%7.2f\n",
        p.plan.scene.name.c_str(), std::string(runner::to_string(kind)).c_str(), verdict.c_str(),
        median(first_ms), f, j, median(setup_ms), median(pass_ms), j / f, fc, jc, jc / fc, steady,
        steady_ms.empty() ? 0.0 : steady / f, median(image_ms));
    std::fflush(stdout);
  }
  return failures ? 1 : 0;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

int usage() {
  std::fprintf(stderr,
               "usage: check_bench [DIR] [--rounds N] [--frames N] [--steady N] [--warm-loop N] "
               "[--backend llvmpipe|softpipe|all] [--image-path] [--no-report-images]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--rounds" || a == "--frames") {
      const char* v = value();
      if (v == nullptr || std::atoi(v) < 1) return usage();
      (a == "--rounds" ? o.rounds : o.frames_per_draw) = std::atoi(v);
    } else if (a == "--steady") {
      const char* v = value();
      if (v == nullptr || std::atoi(v) < 0) return usage();
      o.steady_judges = std::atoi(v);
    } else if (a == "--warm-loop") {
      const char* v = value();
      if (v == nullptr || std::atoi(v) < 1) return usage();
      o.warm_loop = std::atoi(v);
    } else if (a == "--image-path") {
      o.image_path = true;
    } else if (a == "--no-report-images") {
      o.report_images = false;
    } else if (a == "--backend") {
      const char* v = value();
      if (v == nullptr) return usage();
      if (std::string(v) == "all") continue;
      const auto kind = runner::backend_kind_from_string(v);
      if (!kind) return usage();
      o.backends = {*kind};
    } else if (!a.empty() && a[0] != '-') {
      o.dir = a;
    } else {
      return usage();
    }
  }
  std::vector<extremes::PreparedProgram> programs;
  for (const auto& file : scene::find_scene_files(o.dir)) {
    Diagnostics d;
    if (auto p = extremes::prepare_program(file, extremes::HostChange::None, d))
      programs.push_back(std::move(*p));
    else
      std::fprintf(stderr, "%s: not prepared\n", file.string().c_str());
  }
  if (programs.empty()) return usage();
  std::printf("load average at start: %s; %d rounds, %d steady frames per draw; %u cores\n",
              load_average().c_str(), o.rounds, o.frames_per_draw + 1,
              std::thread::hardware_concurrency());
  std::printf("%-30s %-8s %-6s %7s %7s %8s %6s %6s %6s | %7s %8s %6s | %7s %6s | %7s\n", "program",
              "backend", "verdict", "first", "frame", "ref+cmp", "setup", "pass", "ratio", "frame",
              "ref+cmp", "ratio", "steady", "ratio", "images");
  std::printf("%-53s wall ms%32s CPU ms%17s wall ms%10s wall ms\n", "", "", "", "");
  int status = 0;
  for (const auto kind : o.backends) {
    std::fflush(stdout);
    const pid_t child = fork();
    if (child < 0) return 1;
    if (child == 0) _exit(bench_backend(kind, programs, o));
    int wstatus = 0;
    waitpid(child, &wstatus, 0);
    if (!WIFEXITED(wstatus) || WEXITSTATUS(wstatus) != 0) status = 1;
  }
  std::printf("load average at end: %s\n", load_average().c_str());
  std::printf(
      "medians; frame = clear + draw + glFinish (steady, readback not included); ref+cmp = "
      "judge_frame's "
      "reference_ms + compare_ms; ratio = ref+cmp / frame; CPU = the process's CPU time (every "
      "thread); "
      "steady = ref+cmp of the same frame judged again at once (--steady N times a round), threads "
      "awake and "
      "caches warm as for the backend's steady frames; images = the plain path, whole images then "
      "compare_frame (--image-path)\n");
  return status;
}
