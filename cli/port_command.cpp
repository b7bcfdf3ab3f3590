// `shadecheck port FILES... --target T [-o OUT | --out-dir DIR] [-O0 | -O]`: each file ported
// (validator/port.h), files that make a program (A.vert with A.frag, or one of each) as a
// program, then every port compiled and linked by the driver in a context of its target's
// version (runner/program_check.h) before anything is written. docs/port.md.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <map>

#include <fmt/format.h>

#include "cli/colour.h"
#include "cli/commands.h"
#include "cli/file_jobs.h"
#include "cli/inputs.h"
#include "report/diagnostic_wire.h"
#include "report/atomic_file.h"
#include "report/output_dir.h"
#include "report/render.h"
#include "runner/program_check.h"
#include "validator/port.h"

namespace shadecheck::cli {

namespace {

namespace fs = std::filesystem;

struct PortArgs {
  std::vector<std::string> files;
  std::string target;
  std::string output;
  std::string out_dir;
  std::string stage;
  bool o0 = false, o = false;
  bool force = false;  // overwrite files in --out-dir that an earlier port did not write
  std::string colour = "auto";
  FileJobOptions jobs;
};

// What is ported together: a program (both indices) or a lone shader (one of them).
struct Unit {
  std::optional<std::size_t> vertex;
  std::optional<std::size_t> fragment;
};

// Two files of different stages are one program, as for `lint --link`; otherwise A.vert goes
// with A.frag, and a file with no partner is ported on its own.
std::vector<Unit> group(const std::vector<validator::SourceFile>& sources) {
  using validator::Stage;
  if (sources.size() == 2 && sources[0].stage != sources[1].stage) {
    const std::size_t v = sources[0].stage == Stage::Vertex ? 0 : 1;
    return {Unit{v, 1 - v}};
  }
  const auto slot = [](Unit& unit, Stage stage) -> std::optional<std::size_t>& {
    return stage == Stage::Vertex ? unit.vertex : unit.fragment;
  };
  std::vector<Unit> units;
  std::map<std::string, std::size_t> unit_of_stem;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const auto stem = fs::path(sources[i].path).replace_extension().string();
    const auto it = unit_of_stem.find(stem);
    if (it != unit_of_stem.end() && !slot(units[it->second], sources[i].stage)) {
      slot(units[it->second], sources[i].stage) = i;
      continue;
    }
    slot(units.emplace_back(), sources[i].stage) = i;  // a new stem, or the same stage again
    unit_of_stem[stem] = units.size() - 1;
  }
  return units;
}

// The driver's messages point into the ported text, which is not on disk: say so.
void adopt_driver_diagnostics(const runner::ProgramCheckResult& result, std::string_view target,
                              const std::string& fallback_file, Diagnostics& diags) {
  for (Diagnostic d : result.diagnostics.items()) {
    const std::string where = d.line > 0 ? fmt::format(", line {}", d.line) : "";
    d.message = fmt::format(
        "the {} port{} in a {} context: {}", target, where,
        result.gl_version.empty() ? std::string("GL") : "GL " + result.gl_version, d.message);
    if (d.file.empty()) d.file = fallback_file;
    d.line = 0;
    d.column = 0;
    diags.add(std::move(d));
  }
}

// A shader file's port keeps its name; one found in a JavaScript or HTML file is named for the
// file and the line it starts on: LightedCube.js's first shader, at line 4, is LightedCube.4.vert.
std::string port_file_name(const validator::SourceFile& source) {
  if (!source.origin || source.origin->start.line == 0)
    return fs::path(source.path).filename().string();
  const fs::path host(source.origin->files[source.origin->start.file]);
  return fmt::format("{}.{}.{}", host.stem().string(), source.origin->start.line,
                     source.stage == validator::Stage::Vertex ? "vert" : "frag");
}

int run_port(const PortArgs& args) {
  Diagnostics diags;
  const auto finish = [&](int code) {
    render_text(diags, std::cerr, wants_colour(args.colour, STDERR_FILENO));
    return code;
  };
  const auto target = validator::port_target_from_name(args.target);
  if (!target) {  // CLI11's check refuses it first; kept for callers that bypass it
    diags.error(
        "", 0, 0, "usage",
        fmt::format("unknown target '{}'; choose {}", args.target, validator::port_target_names()));
    return finish(kExitUsage);
  }
  if (!args.output.empty() && args.files.size() > 1) {
    diags.error("", 0, 0, "usage",
                fmt::format("-o names one file but {} shaders were given; use --out-dir",
                            args.files.size()));
    return finish(kExitUsage);
  }
  if (!args.out_dir.empty() && !fs::is_directory(args.out_dir)) {
    diags.error(args.out_dir, 0, 0, "output", "the output directory does not exist");
    return finish(kExitUsage);
  }
  LoadedInputs inputs = load_inputs(args.files, args.stage, diags);
  if (inputs.input_error) return finish(kExitUsage);
  const auto& sources = inputs.sources;

  // Where each port goes; refused before any work: a port onto its own source, or two ports
  // onto one file (a/X.vert and b/X.vert into one --out-dir).
  std::vector<std::string> destinations(sources.size());
  std::map<std::string, std::size_t> taken;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    if (!args.output.empty())
      destinations[i] = args.output;
    else if (!args.out_dir.empty())
      destinations[i] = (fs::path(args.out_dir) / port_file_name(sources[i])).string();
    if (!destinations[i].empty() && !taken.emplace(destinations[i], i).second) {
      diags.error(destinations[i], 0, 0, "usage",
                  fmt::format("both {} and {} would be ported to this file",
                              sources[taken[destinations[i]]].path, sources[i].path));
      return finish(kExitUsage);
    }
    std::error_code ec;
    if (!destinations[i].empty() && fs::equivalent(destinations[i], sources[i].path, ec)) {
      diags.error(destinations[i], 0, 0, "usage",
                  "the port would overwrite its own source; choose another -o or --out-dir");
      return finish(kExitUsage);
    }
  }
  // --out-dir shares its folder with other files: only the ports' own names are written, and a
  // file there that no earlier port wrote is not overwritten (report/output_dir.h).
  std::vector<std::string> names;
  for (const auto& d : destinations) names.push_back(fs::path(d).filename().string());
  constexpr std::string_view kCommand = "port --out-dir";
  if (!args.out_dir.empty() && !may_write_files(args.out_dir, names, kCommand, args.force, diags))
    return finish(kExitUsage);

  validator::PortOptions options;
  options.target = *target;
  options.optimization =
      args.o ? validator::Optimization::Performance : validator::Optimization::None;
  // Each unit is ported in a worker process, so that a crash inside glslang, SPIRV-Tools or
  // SPIRV-Cross costs that unit alone. The result is the vertex and the fragment port's text
  // (empty where there is none), then the diagnostics.
  std::vector<std::optional<std::string>> ports(sources.size());
  std::vector<runner::ProgramCheckRequest> requests;
  std::vector<std::string> request_files;  // a file to blame for a context-wide failure
  const auto need = validator::gl_context_for(*target);
  const auto units = group(sources);
  std::size_t next = 0;
  const auto worker = worker_limits(args.jobs);
  warm_up_front_end();
  isolation::run_jobs(
      [&]() -> std::optional<std::string> {
        return next < units.size() ? std::optional(std::to_string(next++)) : std::nullopt;
      },
      [&](const std::string& job) {
        const Unit& unit = units[std::stoul(job)];
        Diagnostics found;
        std::string vertex, fragment;
        if (unit.vertex && unit.fragment) {
          if (auto program = validator::port_program(sources[*unit.vertex], sources[*unit.fragment],
                                                     options, found)) {
            vertex = std::move(program->vertex.text);
            fragment = std::move(program->fragment.text);
          }
        } else if (auto port = validator::port_shader(
                       sources[unit.vertex ? *unit.vertex : *unit.fragment], options, found)) {
          (unit.vertex ? vertex : fragment) = std::move(port->text);
        }
        // A shader found in a JavaScript or HTML file is named for where it starts: its
        // diagnostics go back to the file's own lines.
        for (const auto member : {unit.vertex, unit.fragment}) {
          if (member) validator::map_to_origin(sources[*member], found);
        }
        std::string out;
        encode_string(vertex, out);
        encode_string(fragment, out);
        encode_diagnostics(found, out);
        return out;
      },
      [&](const std::string& job, isolation::JobOutcome outcome) {
        const Unit& unit = units[std::stoul(job)];
        const std::string& blamed = sources[unit.vertex ? *unit.vertex : *unit.fragment].path;
        std::string_view payload = outcome.payload;
        auto vertex =
            outcome.status == isolation::JobStatus::Ok ? decode_string(payload) : std::nullopt;
        auto fragment = vertex ? decode_string(payload) : std::nullopt;
        auto found = fragment ? decode_diagnostics(payload) : std::nullopt;
        if (!found) {
          diags.add(isolation::fault_diagnostic(blamed, outcome, worker));
          return;
        }
        diags.append(*found);
        if ((unit.vertex && vertex->empty()) || (unit.fragment && fragment->empty())) return;
        runner::ProgramCheckRequest request;
        request.profile = need.core ? runner::GlProfile::Core : runner::GlProfile::Compatibility;
        request.major_version = need.major;
        request.minor_version = need.minor;
        if (unit.vertex) {
          ports[*unit.vertex] = *vertex;
          request.vertex_source = *vertex, request.vertex_file = sources[*unit.vertex].path;
        }
        if (unit.fragment) {
          ports[*unit.fragment] = *fragment;
          request.fragment_source = *fragment, request.fragment_file = sources[*unit.fragment].path;
        }
        requests.push_back(std::move(request));
        request_files.push_back(blamed);
      },
      worker);
  if (diags.has_errors()) return finish(kExitFindings);

  // The last check: the driver itself, in children (the CLI never makes a GL context).
  runner::IsolationLimits limits;
  limits.timeout_seconds = 20.0;
  limits.requests_per_child = requests.size();  // one context per child serves every program
  const auto checked = runner::compile_and_link(runner::BackendKind::Llvmpipe, requests, limits);
  for (std::size_t i = 0; i < checked.size(); ++i) {
    Diagnostics driver;
    adopt_driver_diagnostics(checked[i], validator::to_string(*target), request_files[i], driver);
    for (const auto& source : sources) validator::map_to_origin(source, driver);
    diags.append(driver);
    if (checked[i].status != runner::RunStatus::Ok && !checked[i].diagnostics.has_errors()) {
      Diagnostics refused;
      refused.error(request_files[i], 0, 0, "backend-compile",
                    "the driver did not accept the port");
      for (const auto& source : sources) validator::map_to_origin(source, refused);
      diags.append(refused);
    }
  }
  if (diags.has_errors()) return finish(kExitFindings);

  // Every check passed: now, and only now, write.
  for (std::size_t i = 0; i < sources.size(); ++i) {
    if (destinations[i].empty())
      std::cout << *ports[i];
    else if (!write_file_atomically(destinations[i], *ports[i], diags))
      return finish(kExitUsage);
  }
  if (!args.out_dir.empty() && !record_written_files(args.out_dir, names, kCommand, diags))
    return finish(kExitUsage);
  return finish(kExitOk);
}

}  // namespace

CLI::Validator port_target_validator() {
  return CLI::Validator(
      [](std::string& name) {
        return validator::port_target_from_name(name)
                   ? std::string()
                   : fmt::format("unknown target '{}'; choose {}", name,
                                 validator::port_target_names());
      },
      "TARGET");
}

void add_port_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PortArgs>();
  auto* cmd = app.add_subcommand(
      "port", "Port GLSL ES 1.00 shaders to desktop GLSL or GLSL ES, checked before written");
  cmd->add_option("files", args->files,
                  "Shader files (.vert, .frag); A.vert and A.frag are ported as a program")
      ->required();
  cmd->add_option("-t,--target", args->target,
                  std::string("Target: ") + std::string(validator::port_target_names()))
      ->required()
      ->check(port_target_validator());
  auto* output = cmd->add_option("-o,--output", args->output,
                                 "Output file (one input only); default: standard output");
  cmd->add_option(
         "--file-timeout", args->jobs.file_timeout,
         "CPU seconds one program may take before it is reported as front-end-timeout (default 10)")
      ->check(CLI::Range(0.01, 3600.0));
  auto* out_dir = cmd->add_option("--out-dir", args->out_dir,
                                  "Directory for the ports, one per input, named as the input");
  output->excludes(out_dir);
  cmd->add_flag(
         "--force", args->force,
         "Overwrite files in --out-dir that shadecheck did not write there (it never removes any)")
      ->needs(out_dir);
  cmd->add_option("-S,--stage", args->stage, "Stage of every file: vert or frag")
      ->check(CLI::IsMember({"vert", "frag"}));
  auto* o0 =
      cmd->add_flag("--O0", args->o0,
                    "No spirv-opt: keeps the shader's locals and arithmetic (default; also -O0)");
  auto* o = cmd->add_flag(
      "-O", args->o,
      "spirv-opt's performance passes first (fuses a*b+c into fma where the target has it)");
  o0->excludes(o);
  add_colour_option(cmd, args->colour);
  cmd->callback([args, &exit_code] { exit_code = run_port(*args); });
}

}  // namespace shadecheck::cli
