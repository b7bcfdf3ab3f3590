// Each user-facing command registers itself on the CLI11 app and leaves its exit code in
// `exit_code` when it runs: 0 success, 1 findings (errors, or warnings under -Werror),
// 2 usage errors or unusable input.
#pragma once

#include <CLI/CLI.hpp>

namespace shadecheck::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFindings = 1;
inline constexpr int kExitUsage = 2;

void add_lint_command(CLI::App& app, int& exit_code);
void add_compile_command(CLI::App& app, int& exit_code);
void add_reflect_command(CLI::App& app, int& exit_code);
void add_check_command(CLI::App& app, int& exit_code);
void add_validate_command(CLI::App& app, int& exit_code);
void add_port_command(CLI::App& app, int& exit_code);
void add_merge_command(CLI::App& app, int& exit_code);
void add_diff_command(CLI::App& app, int& exit_code);
void add_tradeoff_command(CLI::App& app, int& exit_code);
void add_advise_command(CLI::App& app, int& exit_code);
void add_extremes_command(CLI::App& app, int& exit_code);
std::string version_text();

// Accepts a port target's name (glsl120, ..., essl300); check --port and port share it.
CLI::Validator port_target_validator();

int run(int argc, char** argv);

}  // namespace shadecheck::cli
