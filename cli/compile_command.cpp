#include <algorithm>
#include <cstring>
#include <iostream>
#include <utility>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/file_jobs.h"
#include "cli/inputs.h"
#include "report/diagnostic_wire.h"
#include "report/atomic_file.h"
#include "report/render.h"
#include "validator/linter.h"
#include "validator/spirv.h"

namespace shadecheck::cli {

namespace {

struct CompileArgs {
  std::string file;
  std::string output;
  std::string stage;
  bool o0 = false, o = false, os = false;
  bool disassemble = false;
  bool no_source = false;
  PreprocessArgs preprocess;
  FileJobOptions jobs;
};

// What runs in the worker: the ES 1.00 front end, then SPIR-V. The result is the module's
// bytes (empty when there is none), then the diagnostics.
std::string compile_job(const CompileArgs& args) {
  Diagnostics diags;
  LoadedInputs inputs = load_inputs({args.file}, args.stage, diags);
  std::string words;
  // A JavaScript or HTML file may hold both stages: -S picks the one to compile.
  if (!inputs.input_error && inputs.sources.size() > 1 && !args.stage.empty()) {
    std::erase_if(inputs.sources, [&](const validator::SourceFile& s) {
      return s.stage != validator::stage_from_name(args.stage);
    });
  }
  if (!inputs.input_error && inputs.sources.size() != 1) {
    diags.error(args.file, 0, 0, "input",
                fmt::format("holds {} shaders{}; compile makes one module: choose its stage "
                            "with -S vert|frag",
                            inputs.sources.size(), args.stage.empty() ? "" : " of that stage"));
    inputs.input_error = true;
  }
  if (!inputs.input_error &&
      !validator::preprocess(inputs.sources.front(), preprocess_options(args.preprocess), diags))
    inputs.input_error = true;
  if (!inputs.input_error) {
    const auto& source = inputs.sources.front();
    // The ES 1.00 front end first: its messages speak of the source as written.
    validator::LintOptions lint;
    lint.target = validator::Target::GLES2;
    Diagnostics front = validator::lint_shader(source, lint).diagnostics;
    validator::map_to_origin(source, front);
    for (const auto& d : front.items()) {
      if (d.severity == Severity::Error) diags.add(d);
    }
    if (!diags.has_errors()) {
      validator::SpirvOptions options;
      options.optimization = args.o0   ? validator::Optimization::None
                             : args.os ? validator::Optimization::Size
                                       : validator::Optimization::Performance;
      if (auto module = validator::compile_to_spirv(source, options, diags)) {
        words.assign(reinterpret_cast<const char*>(module->words.data()), module->words.size() * 4);
      }
    }
  }
  return encode_result(words, diags);
}

int run_compile(const CompileArgs& args) {
  Diagnostics diags;
  int code = kExitOk;
  const auto limits = worker_limits(args.jobs);
  bool done = false;
  isolation::run_jobs(
      [&]() -> std::optional<std::string> {
        return std::exchange(done, true) ? std::nullopt : std::optional(args.file);
      },
      [&](const std::string&) { return compile_job(args); },
      [&](const std::string&, isolation::JobOutcome outcome) {
        auto decoded = outcome.status == isolation::JobStatus::Ok ? decode_result(outcome.payload)
                                                                  : std::nullopt;
        if (!decoded) {
          diags.add(isolation::fault_diagnostic(args.file, outcome, limits));
          code = kExitFindings;
          return;
        }
        diags = std::move(decoded->diagnostics);
        const std::string* words = &decoded->text;
        const bool input_error = std::any_of(diags.items().begin(), diags.items().end(),
                                             [](const Diagnostic& d) { return d.rule == "input"; });
        if (input_error) {
          code = kExitUsage;
        } else if (words->empty()) {
          code = kExitFindings;
        } else {
          if (!write_file_atomically(args.output, *words, diags)) code = kExitUsage;
          if (args.disassemble) {
            std::vector<std::uint32_t> module(words->size() / 4);
            std::memcpy(module.data(), words->data(), module.size() * 4);
            std::cout << validator::disassemble(module);
          }
        }
      },
      limits);
  if (args.no_source) {
    render_text(diags, std::cerr);
  } else {
    SourceTexts texts = SourceTexts::from_disk(kMaxHostBytes);
    render_text(diags, std::cerr, texts);
  }
  return code;
}

}  // namespace

void add_compile_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CompileArgs>();
  auto* cmd =
      app.add_subcommand("compile", "Make validated, optimised SPIR-V from a GLSL ES 1.00 shader");
  cmd->add_option("file", args->file,
                  "Shader file (.vert, .frag), or a JavaScript, TypeScript or HTML file with -S "
                  "choosing its shader")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output .spv file")->required();
  cmd->add_option("-S,--stage", args->stage, "Stage: vert or frag")
      ->check(CLI::IsMember({"vert", "frag"}));
  auto* o0 = cmd->add_flag("--O0", args->o0, "No optimisation (also -O0)");
  auto* o = cmd->add_flag("-O", args->o, "Optimise for performance (default)");
  auto* os = cmd->add_flag("--Os", args->os, "Optimise for size (also -Os)");
  o0->excludes(o, os);
  o->excludes(os);
  cmd->add_flag("--disassemble", args->disassemble, "Print the SPIR-V as text on stdout");
  cmd->add_flag("--no-source", args->no_source,
                "Leave out the source line and caret under each diagnostic");
  add_preprocess_options(cmd, args->preprocess);
  cmd->add_option(
         "--file-timeout", args->jobs.file_timeout,
         "CPU seconds the file may take before it is reported as front-end-timeout (default 10)")
      ->check(CLI::Range(0.01, 3600.0));
  cmd->callback([args, &exit_code] { exit_code = run_compile(*args); });
}

}  // namespace shadecheck::cli
