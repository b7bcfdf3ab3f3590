// Running the built CLI as a user would, and capturing what it prints.
#pragma once

#include <string>
#include <vector>

namespace shadecheck::test {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs build/bin/shadecheck with `args` in `cwd` (the source tree by default).
CliRun run_cli(const std::vector<std::string>& args,
               const std::string& cwd = SHADECHECK_SOURCE_DIR);
// Runs any program (args[0], looked up on PATH) the same way, standard input from /dev/null.
CliRun run_command(const std::vector<std::string>& args,
                   const std::string& cwd = SHADECHECK_SOURCE_DIR);

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);
// A fresh empty directory under the system temporary directory.
std::string make_temp_dir();
// Golden files: compare, or rewrite them when SHADECHECK_UPDATE_GOLDEN=1.
bool updating_goldens();

}  // namespace shadecheck::test
