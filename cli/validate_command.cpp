// `shadecheck validate [DIR]`: lint every program under DIR as WebGL 1 (WebGL 2 for a
// '#version 300 es' shader) and compile each stage to validated SPIR-V, with one line per
// program and a summary. The shader CI check in one command.
#include <unistd.h>

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "cli/colour.h"
#include "cli/commands.h"
#include "cli/counting.h"
#include "cli/file_jobs.h"
#include "cli/inputs.h"
#include "report/diagnostic_wire.h"
#include "report/codequality.h"
#include "report/github_annotations.h"
#include "report/render.h"
#include "report/sarif.h"
#include "validator/linter.h"
#include "validator/spirv.h"

namespace shadecheck::cli {

namespace {

struct ValidateArgs {
  std::string dir = "shaders";
  std::string format = "text";
  bool werror = false;
  std::vector<std::string> include;
  std::string colour = "auto";
  FileJobOptions jobs;
};

struct ProgramOutcome {
  std::string name;
  bool ok = true;
  int errors = 0, warnings = 0;
};

std::vector<std::string> shader_files(const std::filesystem::path& dir,
                                      const std::vector<std::string>& include) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const auto ext = e.path().extension();
    const std::string name = e.path().filename().string();
    const bool included = std::any_of(include.begin(), include.end(), [&](const std::string& g) {
      return ::fnmatch(g.c_str(), name.c_str(), 0) == 0;
    });
    if (e.is_regular_file() && (ext == ".vert" || ext == ".frag" || included))
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string counts(const Diagnostics& d) {
  const int e = d.count(Severity::Error), w = d.count(Severity::Warning);
  return fmt::format("{} error{}, {} warning{}", e, e == 1 ? "" : "s", w, w == 1 ? "" : "s");
}

// Text diagnostics go to standard error (the per-program lines, results, went to standard
// output as they came); a document format is the whole of standard output.
void emit(const ValidateArgs& args, const Diagnostics& diags, int files,
          const std::vector<ProgramOutcome>& programs) {
  if (args.format == "json") {
    auto j = to_json(diags, files);
    j["programs"] = nlohmann::json::array();
    for (const auto& p : programs) {
      j["programs"].push_back(
          {{"program", p.name}, {"ok", p.ok}, {"errors", p.errors}, {"warnings", p.warnings}});
    }
    std::cout << dump_json(j, 2) << "\n";
  } else if (args.format == "sarif") {
    std::cout << dump_json(to_sarif(diags, SHADECHECK_VERSION), 2) << "\n";
  } else if (args.format == "codequality") {
    std::cout << dump_json(to_codequality(diags), 2) << "\n";
  } else {
    render_text(diags, std::cerr, wants_colour(args.colour, STDERR_FILENO));
  }
  // As in lint: annotations beside a document go to standard error, which the runner reads too.
  if (running_in_github_actions())
    (args.format == "text" ? std::cout : std::cerr) << github_annotations(diags);
}

// What runs in a worker for one program: lint both stages, compile each that linted cleanly to
// validated SPIR-V, and check the pair as a program.
std::string validate_program(const std::string& vertex_path, const std::string& fragment_path) {
  Diagnostics diags;
  const validator::LintOptions options;
  std::vector<validator::SourceFile> sources;
  std::vector<validator::LintResult> lint;
  for (const auto& path : {vertex_path, fragment_path}) {
    auto source = validator::load_source(path, std::nullopt, diags);
    if (!source) continue;
    lint.push_back(validator::lint_shader(*source, options));
    diags.append(lint.back().diagnostics);
    if (!lint.back().diagnostics.has_errors()) validator::compile_to_spirv(*source, {}, diags);
    sources.push_back(std::move(*source));
  }
  if (sources.size() == 2)
    diags.append(validator::lint_program(lint[0], lint[1], sources[0], sources[1], options));
  std::string out;
  encode_diagnostics(diags, out);
  return out;
}

// A diagnostic of the SPIR-V stages speaks of the lifted text, whose lines are not the file's:
// it is moved to where the shader starts.
void adopt_spirv(const validator::SourceFile& source, Diagnostics spirv, Diagnostics& diags) {
  for (auto& d : spirv.items()) {
    if (d.file == source.path) d.line = d.column = 0;
  }
  validator::map_to_origin(source, spirv);
  diags.append(spirv);
}

// The same for a JavaScript, TypeScript or HTML file: each of its shaders linted and compiled,
// and the programs its shaders make (host_programs) checked.
std::string validate_host_file(const std::string& path) {
  Diagnostics diags;
  const validator::LintOptions options;
  std::vector<validator::SourceFile> sources;
  std::vector<validator::LintResult> lint;
  std::vector<std::string> names;
  if (auto file = load_shaders(path, std::nullopt, diags)) {
    names = file->names;
    for (auto& source : file->shaders) {
      lint.push_back(validator::lint_shader(source, options));
      Diagnostics own = lint.back().diagnostics;
      validator::map_to_origin(source, own);
      diags.append(own);
      if (!lint.back().diagnostics.has_errors()) {
        Diagnostics spirv;
        validator::compile_to_spirv(source, {}, spirv);
        adopt_spirv(source, std::move(spirv), diags);
      }
      sources.push_back(std::move(source));
    }
  }
  const HostPrograms programs = host_programs(sources, names);
  for (const auto& [vertex, fragment] : programs.programs) {
    Diagnostics program = validator::lint_program(lint[vertex], lint[fragment], sources[vertex],
                                                  sources[fragment], options);
    validator::map_to_origin(sources[vertex], program);
    validator::map_to_origin(sources[fragment], program);
    diags.append(program);
  }
  diags.append(programs.notes);
  diags.sort();
  std::string out;
  encode_diagnostics(diags, out);
  return out;
}

int run_validate(const ValidateArgs& args) {
  Diagnostics diags;
  std::error_code ec;
  const bool text = args.format == "text";
  if (!std::filesystem::is_directory(args.dir, ec)) {
    diags.error(args.dir, 0, 0, "input", "not a directory of shaders");
    emit(args, diags, 0, {});
    return kExitUsage;
  }
  const auto files = shader_files(args.dir, args.include);
  bool input_error = false;
  std::vector<std::vector<std::string>> programs;
  for (auto& group : pair_paths(files, std::nullopt)) {
    // A JavaScript, TypeScript or HTML file is a job of its own: its shaders make its programs.
    if (group.size() == 2 || is_host_file(group[0])) {
      programs.push_back(std::move(group));
      continue;
    }
    report_unpaired(group[0], std::nullopt, diags);
    input_error = true;
  }
  warm_up_front_end();
  int failed = 0;
  std::vector<ProgramOutcome> outcomes;
  std::size_t next = 0;
  const auto limits = worker_limits(args.jobs);
  isolation::run_jobs(
      [&]() -> std::optional<std::string> {
        if (next == programs.size()) return std::nullopt;
        return std::to_string(next++);
      },
      [&](const std::string& job) {
        const auto& program = programs[std::stoul(job)];
        return program.size() == 1 ? validate_host_file(program[0])
                                   : validate_program(program[0], program[1]);
      },
      [&](const std::string& job, isolation::JobOutcome outcome) {
        const auto& program = programs[std::stoul(job)];
        std::string_view payload = outcome.payload;
        auto decoded =
            outcome.status == isolation::JobStatus::Ok ? decode_diagnostics(payload) : std::nullopt;
        Diagnostics result;
        if (decoded)
          result = std::move(*decoded);
        else
          result.add(isolation::fault_diagnostic(program[0], outcome, limits));
        for (const auto& d : result.items()) input_error = input_error || d.rule == "input";
        const bool ok =
            !result.has_errors() && !(args.werror && result.count(Severity::Warning) > 0);
        failed += ok ? 0 : 1;
        const auto name = program.size() == 1
                              ? std::filesystem::path(program[0]).filename().string()
                              : std::filesystem::path(program[0]).stem().string();
        if (text)
          std::cout << fmt::format("{:<34} {}  ({})\n", name, ok ? "ok  " : "FAIL", counts(result))
                    << std::flush;
        outcomes.push_back(
            {name, ok, result.count(Severity::Error), result.count(Severity::Warning)});
        diags.append(result);
      },
      limits);
  emit(args, diags, static_cast<int>(files.size()), outcomes);
  if (text)
    std::cout << fmt::format("{}: {} passed lint and SPIR-V validation, {} failed\n",
                             count_of(programs.size(), "program"),
                             programs.size() - static_cast<std::size_t>(failed), failed);
  if (input_error) return kExitUsage;
  return failed > 0 ? kExitFindings : kExitOk;
}

}  // namespace

void add_validate_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ValidateArgs>();
  auto* cmd = app.add_subcommand("validate",
                                 "Lint and compile every program (A.vert + A.frag) in a directory");
  cmd->add_option("dir", args->dir, "Directory of shaders (default: shaders)");
  cmd->add_option("--format", args->format,
                  "text (default), json, sarif (SARIF 2.1.0) or codequality (GitLab)")
      ->check(CLI::IsMember({"text", "json", "sarif", "codequality"}));
  cmd->add_flag("--Werror", args->werror, "Count warnings as failures (also spelled -Werror)");
  cmd->add_option("--include", args->include,
                  "Also take the directory's files whose name matches GLOB, such as '*.js' "
                  "(repeatable)")
      ->allow_extra_args(false);
  add_colour_option(cmd, args->colour);
  add_file_job_options(cmd, args->jobs);
  cmd->callback([args, &exit_code] { exit_code = run_validate(*args); });
}

}  // namespace shadecheck::cli
