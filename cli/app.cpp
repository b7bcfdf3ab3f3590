#include <algorithm>
#include <iostream>

#include "cli/commands.h"
#include "cli/depfile.h"
#include "cli/help.h"

namespace shadecheck::cli {

namespace {
// Compiler-style spellings (-Werror, -O0, -Os) that CLI11 only takes with two dashes.
std::string respell(std::string_view word) {
  if (word == "-Werror" || word == "-O0" || word == "-Os") return "-" + std::string(word);
  if (auto depfile = respell_depfile_word(word)) return *depfile;
  return std::string(word);
}
}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"shadecheck: lint, compile, port and numerically check GLSL ES shaders",
               "shadecheck"};
  app.require_subcommand(1);
  // Asked only when --version is given: finding the running Mesa starts a child process.
  app.set_version_flag("--version", std::function<std::string()>(version_text));
  int exit_code = kExitOk;
  add_lint_command(app, exit_code);
  add_compile_command(app, exit_code);
  add_reflect_command(app, exit_code);
  add_validate_command(app, exit_code);
  add_check_command(app, exit_code);
  add_port_command(app, exit_code);
  add_merge_command(app, exit_code);
  add_diff_command(app, exit_code);
  add_tradeoff_command(app, exit_code);
  add_advise_command(app, exit_code);
  add_extremes_command(app, exit_code);
  app.footer("Run 'shadecheck help COMMAND' for a command's options.");
  const std::vector<std::string> args(argv + std::min(argc, 1), argv + argc);
  if (auto answered = answer_before_parsing(app, args)) return *answered;
  std::vector<std::string> words;
  for (int i = argc - 1; i >= 1; --i) words.emplace_back(respell(argv[i]));
  try {
    app.parse(words);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "shadecheck: error: " << e.what() << "\n" << usage_hint(app, args);
    return kExitUsage;
  } catch (const std::exception& e) {
    // The libraries report through diagnostics; anything thrown here is a bug, said plainly.
    std::cerr << "shadecheck: internal error: " << e.what() << "\n";
    return kExitUsage;
  }
  return exit_code;
}

}  // namespace shadecheck::cli
