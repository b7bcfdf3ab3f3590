// tradeoff_bench: the timing kernels behind `shadecheck tradeoff`, under Google Benchmark.
//
//   Frame/<evaluation>/<divisions>/<index bits>  one frame (clear + draw + glFinish) of the
//   point-lit
//        sphere at 400 px, on the backend this process runs
//        (--backend=llvmpipe|softpipe|llvmpipe-fp32; one OSMesa driver per process, so one backend
//        per run). Manual time: each iteration is one draw whose steady frames are timed, and the
//        median of those is the iteration's time. Index bits 16 or 32 tell the mesh's index width
//        apart from its size.
//   AnalyticSphere/<canvas>   the exact picture the sweep measures against
//   (reference/analytic_sphere.h). FrameError/<canvas>       the error figures of one frame against
//   it (tradeoff/measure.h).
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include <benchmark/benchmark.h>

#include "reference/analytic_sphere.h"
#include "scene/scene_reader.h"
#include "tradeoff/measure.h"
#include "tradeoff/sweep.h"

namespace {

using namespace shadecheck;

const std::string kShaders = std::string(SHADECHECK_SOURCE_DIR) + "/shaders/";
tradeoff::SweepBackend g_backend = tradeoff::SweepBackend::Llvmpipe;

runner::Backend& backend() {
  static std::unique_ptr<runner::Backend> made = [] {
    // Before the first context, as the sweep's children do (runner/isolated_run.h).
    if (g_backend == tradeoff::SweepBackend::LlvmpipeFp32)
      setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);
    const auto kind = g_backend == tradeoff::SweepBackend::Softpipe ? runner::BackendKind::Softpipe
                                                                    : runner::BackendKind::Llvmpipe;
    setenv("GALLIUM_DRIVER", std::string(runner::to_string(kind)).c_str(), 1);
    Diagnostics diags;
    auto b = runner::make_backend(kind, diags);
    if (!b) {
      std::cerr << "tradeoff_bench: no backend: "
                << (diags.empty() ? "" : diags.items().front().message) << "\n";
      std::exit(2);
    }
    return b;
  }();
  return *made;
}

void frame(benchmark::State& state, scene::Evaluation evaluation) {
  const int divisions = static_cast<int>(state.range(0));
  const bool wide = state.range(1) == 32;
  tradeoff::Configuration config;
  config.divisions = divisions;
  config.canvas = 400;
  config.precision = "mediump";
  const bool per_fragment = evaluation == scene::Evaluation::PerFragment;
  Diagnostics diags;
  auto request =
      tradeoff::plan_draw(kShaders + (per_fragment ? "PointLightedSphere_perFragment.scene.toml"
                                                   : "PointLightedSphere.scene.toml"),
                          config, diags);
  if (!request) {
    state.SkipWithError("the draw could not be planned");
    return;
  }
  request->wide_indices = wide;
  request->timed_frames = 9;
  for (auto _ : state) {
    Diagnostics drawn;
    const auto result = backend().draw(*request, drawn);
    if (!result) {
      state.SkipWithError("the draw failed");
      return;
    }
    std::vector<double> times = result->frame_times_ms;
    state.SetIterationTime(tradeoff::quantile(times, 0.5) / 1000.0);
    state.counters["fragments"] = static_cast<double>(tradeoff::covered_pixels(*result));
  }
  state.counters["vertices"] = static_cast<double>(request->mesh.positions.size());
}

scene::Scene sphere_scene() {
  Diagnostics diags;
  auto s = scene::read_scene(kShaders + "PointLightedSphere_perFragment.scene.toml", diags);
  if (!s) std::exit(2);
  return *s;
}

void analytic_sphere(benchmark::State& state) {
  const auto s = sphere_scene();
  const auto host = reference::host_matrices(s);
  const int size = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(reference::analytic_sphere(s, host, size, size));
}

void frame_error(benchmark::State& state) {
  const auto s = sphere_scene();
  const int size = static_cast<int>(state.range(0));
  const auto exact = reference::analytic_sphere(s, reference::host_matrices(s), size, size);
  runner::FrameResult frame;  // the exact picture itself, rounded to float: every pixel is compared
  frame.width = frame.height = size;
  for (const auto& p : exact.pixels)
    for (int c = 0; c < 4; ++c)
      frame.rgba.push_back(p.covered ? static_cast<float>(p.rgba[c]) : -1.0F);
  for (auto _ : state) benchmark::DoNotOptimize(tradeoff::frame_error(frame, exact));
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--backend=", 10) != 0) continue;
    const auto b = tradeoff::sweep_backend_from_string(argv[i] + 10);
    if (!b) {
      std::cerr << "tradeoff_bench: --backend is llvmpipe, softpipe or llvmpipe-fp32\n";
      return 2;
    }
    g_backend = *b;
    for (int j = i; j + 1 < argc; ++j)
      argv[j] = argv[j + 1];  // not one of Google Benchmark's flags
    --argc;
    break;
  }
  for (const auto& [name, evaluation] :
       {std::pair{"Frame/per-vertex", scene::Evaluation::PerVertex},
        std::pair{"Frame/per-fragment", scene::Evaluation::PerFragment}}) {
    auto* b = benchmark::RegisterBenchmark(name, frame, evaluation);
    b->ArgNames({"divisions", "index_bits"})
        ->UseManualTime()
        ->Iterations(3)
        ->Unit(benchmark::kMillisecond);
    for (int d : {4, 16, 64, 128}) b->Args({d, 16})->Args({d, 32});
    b->Args({256, 32});
  }
  benchmark::RegisterBenchmark("AnalyticSphere", analytic_sphere)
      ->Arg(200)
      ->Arg(400)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("FrameError", frame_error)
      ->Arg(200)
      ->Arg(400)
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
