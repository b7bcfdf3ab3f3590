#include <algorithm>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <utility>

#include <fmt/format.h>

#include <unistd.h>

#include "cli/colour.h"
#include "cli/commands.h"
#include "cli/depfile.h"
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
  std::string stdin_filename;
  std::string colour = "auto";
  DepfileArgs deps;
  PreprocessArgs preprocess;
  FileJobOptions jobs;
};

// The one shader the command line names, with -D, -U and #include applied; nullopt after an
// input error.
std::optional<validator::SourceFile> prepared_source(
    const CompileArgs& args, const std::optional<validator::SourceFile>& standard_input,
    Diagnostics& diags) {
  LoadedInputs inputs;
  if (standard_input)
    inputs.sources.push_back(*standard_input);
  else
    inputs = load_inputs({args.file}, args.stage, diags);
  if (inputs.input_error) return std::nullopt;
  // A JavaScript or HTML file may hold both stages: -S picks the one to compile.
  if (inputs.sources.size() > 1 && !args.stage.empty()) {
    std::erase_if(inputs.sources, [&](const validator::SourceFile& s) {
      return s.stage != validator::stage_from_name(args.stage);
    });
  }
  if (inputs.sources.size() != 1) {
    diags.error(args.file, 0, 0, "input",
                fmt::format("holds {} shaders{}; compile makes one module: choose its stage "
                            "with -S vert|frag",
                            inputs.sources.size(), args.stage.empty() ? "" : " of that stage"));
    return std::nullopt;
  }
  if (!validator::preprocess(inputs.sources.front(), preprocess_options(args.preprocess), diags))
    return std::nullopt;
  return std::move(inputs.sources.front());
}

// What runs in the worker: the ES 1.00 front end, then SPIR-V. The result is the module's
// bytes (empty when there is none), then the diagnostics.
std::string compile_job(const CompileArgs& args,
                        const std::optional<validator::SourceFile>& standard_input) {
  Diagnostics diags;
  std::string words;
  const auto prepared = prepared_source(args, standard_input, diags);
  if (prepared) {
    const auto& source = *prepared;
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
      Diagnostics spirv;
      if (auto module = validator::compile_to_spirv(source, options, spirv)) {
        words.assign(reinterpret_cast<const char*>(module->words.data()), module->words.size() * 4);
      }
      // The SPIR-V stages speak of the lifted text, whose lines are not the shader's: where the
      // shader was found in a JavaScript or HTML file, they name where it starts.
      if (source.origin) {
        for (auto& d : spirv.items()) {
          if (d.file == source.path) d.line = d.column = 0;
        }
        validator::map_to_origin(source, spirv);
      }
      diags.append(spirv);
    }
  }
  return encode_result(words, diags);
}

// -M and -MD: the make rule of the files the shader is made from, written whole or not at all.
bool write_dependencies(const CompileArgs& args,
                        const std::optional<validator::SourceFile>& standard_input,
                        Diagnostics& diags) {
  const auto source = prepared_source(args, standard_input, diags);
  if (!source) return false;
  std::string target = args.deps.target.empty() ? args.output : args.deps.target;
  if (target.empty()) {
    target = std::filesystem::path(args.file == "-" ? source->path : args.file)
                 .filename()
                 .replace_extension(".spv")
                 .string();
  }
  const auto rule = make_rule(target, source_files(*source), diags);
  if (!rule) return false;
  if (args.deps.only && args.deps.file.empty()) {
    std::cout << *rule;
    return true;
  }
  return write_file_atomically(
      args.deps.file.empty() ? default_depfile(args.output) : args.deps.file, *rule, diags);
}

int run_compile(const CompileArgs& args) {
  Diagnostics diags;
  int code = kExitOk;
  if (args.output.empty() && !args.deps.only) {
    std::cerr << "shadecheck: error: compile needs -o FILE for the module (or -M for its make "
                 "rule alone)\n"
              << "Run 'shadecheck compile --help' for its options.\n";
    return kExitUsage;
  }
  std::optional<validator::SourceFile> standard_input;
  const bool colour = wants_colour(args.colour, STDERR_FILENO);
  SourceTexts texts = SourceTexts::from_disk(kMaxHostBytes);
  if (args.file == "-") {
    standard_input = read_standard_input(args.stage, args.stdin_filename, diags);
    if (!standard_input ||
        !validator::check_source_text(standard_input->path, standard_input->text, diags)) {
      render_text(diags, std::cerr, colour);
      return kExitUsage;
    }
    texts.add(standard_input->path, standard_input->text);
  }
  if (args.deps.only) {
    code = write_dependencies(args, standard_input, diags) ? kExitOk : kExitUsage;
    render_text(diags, std::cerr, texts, colour);
    return code;
  }
  const auto limits = worker_limits(args.jobs);
  bool done = false;
  isolation::run_jobs(
      [&]() -> std::optional<std::string> {
        return std::exchange(done, true) ? std::nullopt : std::optional(args.file);
      },
      [&](const std::string&) { return compile_job(args, standard_input); },
      [&](const std::string&, isolation::JobOutcome outcome) {
        auto decoded = outcome.status == isolation::JobStatus::Ok ? decode_result(outcome.payload)
                                                                  : std::nullopt;
        if (!decoded) {
          diags.add(isolation::fault_diagnostic(standard_input ? standard_input->path : args.file,
                                                outcome, limits));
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
          if (code == kExitOk && args.deps.beside &&
              !write_dependencies(args, standard_input, diags))
            code = kExitUsage;
          if (args.disassemble) {
            std::vector<std::uint32_t> module(words->size() / 4);
            std::memcpy(module.data(), words->data(), module.size() * 4);
            std::cout << validator::disassemble(module);
          }
        }
      },
      limits);
  if (args.no_source) {
    render_text(diags, std::cerr, colour);
  } else {
    render_text(diags, std::cerr, texts, colour);
  }
  return code;
}

}  // namespace

void add_compile_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CompileArgs>();
  auto* cmd =
      app.add_subcommand("compile", "Make validated, optimised SPIR-V from a GLSL ES 1.00 shader");
  cmd->add_option("file", args->file,
                  "Shader file (.vert, .frag), a JavaScript, TypeScript or HTML file with -S "
                  "choosing its shader, or - for standard input")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output .spv file (required but with -M)");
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
  add_stdin_filename_option(cmd, args->stdin_filename);
  add_colour_option(cmd, args->colour);
  add_depfile_options(cmd, args->deps);
  add_preprocess_options(cmd, args->preprocess);
  cmd->add_option(
         "--file-timeout", args->jobs.file_timeout,
         "CPU seconds the file may take before it is reported as front-end-timeout (default 10)")
      ->check(CLI::Range(0.01, 3600.0));
  cmd->callback([args, &exit_code] { exit_code = run_compile(*args); });
}

}  // namespace shadecheck::cli
