// `shadecheck validate [DIR]`: lint every program under DIR as WebGL 1 and compile each stage to
// validated SPIR-V, with one line per program and a summary. The shader CI check in one command.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/inputs.h"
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
};

struct ProgramOutcome {
  std::string name;
  bool ok = true;
  int errors = 0, warnings = 0;
};

std::vector<std::string> shader_files(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".vert" || ext == ".frag")) files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string counts(const Diagnostics& d) {
  const int e = d.count(Severity::Error), w = d.count(Severity::Warning);
  return fmt::format("{} error{}, {} warning{}", e, e == 1 ? "" : "s", w, w == 1 ? "" : "s");
}

// Text goes to standard error (the per-program lines were printed as they came); a document
// format is the whole of standard output.
void emit(const ValidateArgs& args, const Diagnostics& diags, int files, const std::vector<ProgramOutcome>& programs) {
  if (args.format == "json") {
    auto j = to_json(diags, files);
    j["programs"] = nlohmann::json::array();
    for (const auto& p : programs) {
      j["programs"].push_back({{"program", p.name}, {"ok", p.ok}, {"errors", p.errors}, {"warnings", p.warnings}});
    }
    std::cout << dump_json(j, 2) << "\n";
  } else if (args.format == "sarif") {
    std::cout << dump_json(to_sarif(diags, SHADECHECK_VERSION), 2) << "\n";
  } else if (args.format == "codequality") {
    std::cout << dump_json(to_codequality(diags), 2) << "\n";
  } else {
    render_text(diags, std::cerr);
  }
  // As in lint: annotations beside a document go to standard error, which the runner reads too.
  if (running_in_github_actions()) (args.format == "text" ? std::cout : std::cerr) << github_annotations(diags);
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
  const auto files = shader_files(args.dir);
  LoadedInputs inputs = load_inputs(files, "", diags);
  const validator::LintOptions options;
  std::vector<validator::LintResult> lint;
  ProgressLine progress(wants_progress(), std::cerr);
  for (const auto& s : inputs.sources) {
    progress.update(lint.size(), inputs.sources.size(), "lint " + s.path);
    lint.push_back(validator::lint_shader(s, options));
  }
  progress.finish();
  const auto pairs = pair_programs(inputs.sources, diags, inputs.input_error);
  int failed = 0;
  std::vector<ProgramOutcome> outcomes;
  for (const auto& pair : pairs) {
    progress.update(outcomes.size(), pairs.size(), "SPIR-V " + inputs.sources[pair.vertex].path);
    Diagnostics program;
    for (std::size_t i : {pair.vertex, pair.fragment}) {
      program.append(lint[i].diagnostics);
      if (!lint[i].diagnostics.has_errors()) validator::compile_to_spirv(inputs.sources[i], {}, program);
    }
    program.append(validator::lint_program(lint[pair.vertex], lint[pair.fragment], inputs.sources[pair.vertex],
                                           inputs.sources[pair.fragment], options));
    const bool ok = !program.has_errors() && !(args.werror && program.count(Severity::Warning) > 0);
    failed += ok ? 0 : 1;
    const auto name = std::filesystem::path(inputs.sources[pair.vertex].path).stem().string();
    progress.finish();  // the program's own line starts on a clean line
    if (text) std::cerr << fmt::format("{:<34} {}  ({})\n", name, ok ? "ok  " : "FAIL", counts(program));
    outcomes.push_back({name, ok, program.count(Severity::Error), program.count(Severity::Warning)});
    diags.append(program);
  }
  progress.finish();
  emit(args, diags, static_cast<int>(files.size()), outcomes);
  if (text) std::cerr << fmt::format("{} programs: {} passed lint and SPIR-V validation, {} failed\n", pairs.size(),
                           pairs.size() - static_cast<std::size_t>(failed), failed);
  if (inputs.input_error) return kExitUsage;
  return failed > 0 ? kExitFindings : kExitOk;
}

}  // namespace

void add_validate_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ValidateArgs>();
  auto* cmd = app.add_subcommand("validate", "Lint and compile every program (A.vert + A.frag) in a directory");
  cmd->add_option("dir", args->dir, "Directory of shaders (default: shaders)");
  cmd->add_option("--format", args->format, "text (default), json, sarif (SARIF 2.1.0) or codequality (GitLab)")
      ->check(CLI::IsMember({"text", "json", "sarif", "codequality"}));
  cmd->add_flag("--Werror", args->werror, "Count warnings as failures (also spelled -Werror)");
  cmd->callback([args, &exit_code] { exit_code = run_validate(*args); });
}

}  // namespace shadecheck::cli
