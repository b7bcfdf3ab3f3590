// `shadecheck check --port TARGET`: the proof by running. Each program is ported
// (validator::port_program), and on every backend the port is drawn in a context of its
// target's version (core profile for GLSL 3.30 and 4.50; runner::compile_and_link with a draw)
// while the original is drawn as `check` draws it. The port passes when the reference accepts
// it (judge_frame, the normal judgement) and its image matches the original's within the
// derived bound (compare_with_original); a program that cannot be ported fails with the reason.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "check/conformance.h"
#include "runner/isolated_run.h"
#include "validator/port.h"

namespace shadecheck::check {

// One program ready for a port run.
struct PortProgram {
  ProgramPlan plan;                              // the original's, as `check` plans it
  std::string declared_fragment_precision;       // the original's
  std::optional<validator::PortedProgram> port;  // nullopt: it could not be ported
  Diagnostics port_diagnostics;                  // the porting's (its errors when it failed)
  std::string port_declared_fragment_precision;  // "none" on desktop targets
};

// Reads the scene and its shaders and ports them. nullopt (errors in diags) when the scene or
// a shader cannot be read or planned: bad input, as for `check`. A port that fails is not bad
// input: the result has no port and says why in port_diagnostics.
std::optional<PortProgram> prepare_port(const std::filesystem::path& scene_file,
                                        validator::PortTarget target, Diagnostics& diags);

// Draws the originals and the ports on `backend` and judges each pair: one ProgramRun per
// program, in order, carrying the port's figures and ProgramRun::port. Sets input_error when
// the driver refuses an original (bad input, as for `check`). Call it as run_isolated asks:
// from a process that has made no GL context and runs no other thread. `plain`: judge by the
// plain path (CheckOptions::plain).
std::vector<ProgramRun> run_ports(const std::vector<PortProgram>& programs,
                                  validator::PortTarget target, runner::BackendKind backend,
                                  const runner::IsolationLimits& limits, bool& input_error,
                                  bool plain = false);

// The isolation limits for drawing `programs`: each one's draw timeout set (set_draw_timeout,
// `timeout_seconds` or its work's), and the driver's compile and link of the ports under the
// largest of them.
runner::IsolationLimits port_limits(std::vector<PortProgram>& programs, double timeout_seconds);

// The whole command: every program under `dir`, options.port being set. options.jobs and
// options.progress are not used (the port runs are not parallel); options.shard is honoured.
CheckResult run_port_check(const std::filesystem::path& dir, const CheckOptions& options);

// A port run's verdict from its parts: the port against the reference first (a port that draws
// the wrong lighting is wrong whatever the original did), then the port against the original
// (fail-vs-original), and backend-error when the original did not draw to be compared with.
Judgement judge_port(const PortRun& port);

// One line for the terminal under the run's own: "glsl330 port in core 3.3 asked: 4.5 (Core
// Profile) ...; vs original: max diff 2.05e-03 (0.52 8-bit steps), 0 of 53484 beyond bound;
// original: pass". Empty for a run without a port.
std::string port_summary(const ProgramRun& run);

}  // namespace shadecheck::check
