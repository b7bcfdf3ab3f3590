// Running the catalogue: prepare every case and robust variant, judge the reference against
// itself, draw everything on each backend in child processes, then judge every frame.
#include <algorithm>
#include <chrono>

#include <fmt/format.h>

#include "check/backend_rasterizer.h"
#include "check/plan.h"
#include "extremes/census.h"
#include "extremes/host_change.h"
#include "extremes/study.h"
#include "runner/isolated_run.h"

namespace shadecheck::extremes {

namespace {

std::string first_error(const Diagnostics& diags) {
  for (const auto& d : diags.items()) {
    if (d.severity == Severity::Error) return d.message;
  }
  return "no diagnostic";
}

// A program waiting for its frames: where its result goes, and what it draws.
struct Pending {
  ProgramResult* result = nullptr;
  PreparedProgram program;
};

void prepare_into(ProgramResult& result, const std::filesystem::path& scene, HostChange change,
                  std::vector<Pending>& pending) {
  result.scene_file = scene.string();
  auto prepared = prepare_program(scene, change, result.diagnostics);
  if (!prepared) {
    result.why_not = fmt::format("could not be prepared: {}", first_error(result.diagnostics));
    return;
  }
  result.prepared = true;
  result.declared_fragment_precision = prepared->declared_fragment_precision;
  result.reference = reference_stability(prepared->plan);
  pending.push_back({&result, std::move(*prepared)});
}

// Everything that gets one backend's frame judged, kept from frame to frame.
struct Judge {
  check::ReferenceBuffers buffers;
  reference::Evaluator exact, stable;

  Judge() { buffers.keep_bounds = true; }  // the census reads them

  BackendOutcome operator()(const Pending& p, const runner::IsolatedResult& outcome,
                            runner::BackendKind kind) {
    BackendOutcome b;
    b.backend = kind;
    b.run.program = p.result->label;
    b.run.scene_file = p.result->scene_file;
    b.run.backend = kind;
    b.run.info = outcome.info;
    b.run.diagnostics = outcome.diagnostics;
    if (outcome.status != runner::RunStatus::Ok || !outcome.frame || !outcome.info) {
      b.why_not = fmt::format("{}: {}", runner::to_string(outcome.status),
                              first_error(outcome.diagnostics));
      b.verdict = backend_verdict(b);
      return b;
    }
    b.ran = true;
    const auto& plan = p.program.plan;
    const auto& frame = *outcome.frame;
    check::judge_frame(plan, frame, *outcome.info, p.program.declared_fragment_precision, b.run,
                       buffers);
    // judge_frame keeps its exact image to itself; the same evaluation again, and the stable one.
    auto options = reference::evaluation_options(reference::PrecisionModel::Exact);
    options.raster = check::backend_rasterizer(*outcome.info, plan.scene);
    const auto host = reference::host_matrices(plan.scene);
    const auto& e = exact.evaluate(plan.scene, plan.request.mesh, host, options);
    b.census = take_census(frame, e, buffers.bounds, p.result->reference,
                           depth_ambiguous_pixels(e, plan.request.mesh, options.raster));
    b.run.error = error_image(frame, e);
    const scene::Scene stable_scene = with_cofactor_normal_matrix(plan.scene);
    const auto& s = stable.evaluate(stable_scene, plan.request.mesh,
                                    reference::host_matrices(stable_scene), options);
    b.vs_stable = error_figures(frame, s);
    b.verdict = backend_verdict(b);
    return b;
  }
};

}  // namespace

std::string_view to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::Conforms:
      return "conforms";
    case Verdict::Undefined:
      return "undefined";
    case Verdict::Finding:
      return "finding";
    case Verdict::ReferenceUnstable:
      return "reference-unstable";
  }
  return "finding";
}

StudyResult run_study(const Catalogue& catalogue, const StudyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  StudyResult result;
  result.cases.resize(catalogue.cases.size());  // stays put: Pending points into it
  std::vector<Pending> pending;
  for (std::size_t i = 0; i < catalogue.cases.size(); ++i) {
    CaseResult& c = result.cases[i];
    c.spec = catalogue.cases[i];
    c.original.label = c.spec.name;
    prepare_into(c.original, c.spec.scene, HostChange::None, pending);
    if (!c.spec.robust) continue;
    c.robust.emplace();
    c.robust->label = c.spec.name + " (robust)";
    const auto& variant = *c.spec.robust;
    prepare_into(*c.robust, variant.scene.empty() ? c.spec.scene : variant.scene, variant.host,
                 pending);
  }
  std::vector<runner::DrawRequest> requests;
  requests.reserve(pending.size());
  for (const auto& p : pending) {
    requests.push_back(p.program.plan.request);
    check::set_draw_timeout(requests.back(), options.timeout_seconds);
  }

  runner::IsolationLimits limits;
  limits.timeout_seconds = options.timeout_seconds;
  limits.requests_per_child = std::max<std::size_t>(1, options.requests_per_child);
  Judge judge;
  for (const auto kind : options.backends) {
    if (requests.empty()) break;
    // No thread of ours runs here: run_isolated forks (judge_frame's team threads have ended).
    const auto outcomes = runner::run_isolated(kind, requests, limits);
    bool recorded = false;
    for (std::size_t i = 0; i < pending.size() && i < outcomes.size(); ++i) {
      if (!recorded && outcomes[i].info) {
        result.runs_on.push_back(*outcomes[i].info);
        recorded = true;
      }
      pending[i].result->backends.push_back(judge(pending[i], outcomes[i], kind));
    }
  }
  for (auto& c : result.cases) {
    judge_case(c);
    if (!c.original.prepared) result.diagnostics.append(c.original.diagnostics);
    if (c.robust && !c.robust->prepared) result.diagnostics.append(c.robust->diagnostics);
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace shadecheck::extremes
