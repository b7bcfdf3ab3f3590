// The man page and the bash and zsh completions of `shadecheck`, rendered from the CLI11 app
// that parses its command line (cli/app.cpp), so that a page cannot name an option the parser
// lacks or miss one it has. `shadecheck help --man` and `help --completion bash|zsh` print
// them; cmake/Packaging.cmake writes them into the build for the package.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace shadecheck::packaging {

std::string man_page(const CLI::App& app);
std::string bash_completion(const CLI::App& app);
std::string zsh_completion(const CLI::App& app);

}  // namespace shadecheck::packaging
