#include <iostream>
#include <set>

#include "cli/commands.h"
#include "cli/inputs.h"
#include "cli/progress.h"
#include "report/codequality.h"
#include "report/github_annotations.h"
#include "report/render.h"
#include "report/sarif.h"
#include "validator/linter.h"

namespace shadecheck::cli {

namespace {

struct LintArgs {
  std::vector<std::string> files;
  std::string target = "webgl1";
  std::string stage;
  std::string format = "text";
  std::vector<std::string> disabled;
  bool link = false;
  bool werror = false;
};

int run_lint(const LintArgs& args) {
  Diagnostics diags;
  LoadedInputs inputs = load_inputs(args.files, args.stage, diags);
  validator::LintOptions options;
  options.target = *validator::target_from_name(args.target);
  options.disabled_rules = std::set<std::string>(args.disabled.begin(), args.disabled.end());
  std::vector<validator::LintResult> results;
  ProgressLine progress(wants_progress(), std::cerr);  // a few ms a file: it matters for hundreds
  for (const auto& source : inputs.sources) {
    progress.update(results.size(), inputs.sources.size(), source.path);
    results.push_back(validator::lint_shader(source, options));
    diags.append(results.back().diagnostics);
  }
  progress.finish();
  if (args.link) {
    for (const auto& pair : pair_programs(inputs.sources, diags, inputs.input_error)) {
      diags.append(validator::lint_program(results[pair.vertex], results[pair.fragment], inputs.sources[pair.vertex],
                                           inputs.sources[pair.fragment], options));
    }
  }
  const int files = static_cast<int>(args.files.size());
  if (args.format == "json") {
    std::cout << to_json(diags, files).dump(2) << "\n";
  } else if (args.format == "sarif") {
    std::cout << to_sarif(diags, SHADECHECK_VERSION).dump(2) << "\n";
  } else if (args.format == "codequality") {
    std::cout << to_codequality(diags).dump(2) << "\n";
  } else {
    render_text(diags, std::cerr);
    std::cerr << summary_line(files, diags) << "\n";
  }
  // The runner reads workflow commands from both streams; when standard output carries a
  // document, the annotations go to standard error so that the document stays valid.
  if (running_in_github_actions()) (args.format == "text" ? std::cout : std::cerr) << github_annotations(diags);
  if (inputs.input_error) return kExitUsage;
  if (diags.has_errors() || (args.werror && diags.count(Severity::Warning) > 0)) return kExitFindings;
  return kExitOk;
}

}  // namespace

void add_lint_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<LintArgs>();
  auto* cmd = app.add_subcommand("lint", "Check shaders against GLSL ES 1.00 and the WebGL 1 rules");
  cmd->add_option("files", args->files, "Shader files (.vert, .frag)")->required();
  cmd->add_option("--target", args->target, "webgl1 (default), gles2 or gl")
      ->check(CLI::IsMember({"webgl1", "gles2", "gl"}));
  cmd->add_option("-S,--stage", args->stage, "Stage for every file: vert or frag")
      ->check(CLI::IsMember({"vert", "frag"}));
  cmd->add_flag("--link", args->link, "Also check each vertex/fragment pair as a program");
  cmd->add_option("--format", args->format, "text (default), json, sarif (SARIF 2.1.0) or codequality (GitLab)")
      ->check(CLI::IsMember({"text", "json", "sarif", "codequality"}));
  cmd->add_option("--disable", args->disabled, "Silence a rule id (repeatable, or comma-separated)")
      ->delimiter(',');
  cmd->add_flag("--Werror", args->werror, "Exit 1 on warnings too (also spelled -Werror)");
  cmd->callback([args, &exit_code] { exit_code = run_lint(*args); });
}

}  // namespace shadecheck::cli
