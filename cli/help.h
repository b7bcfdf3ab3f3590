// `shadecheck help [COMMAND]`, and what a command line that names no known command, or that a
// command cannot parse, is told.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace shadecheck::cli {

// Answers `help`, `help COMMAND` and an unknown command before the parser sees them: the exit
// code once answered, nullopt for a command line the parser is to read.
std::optional<int> answer_before_parsing(CLI::App& app, const std::vector<std::string>& args);

// The line after a parse error: the --help of the command the arguments name, or the
// program's when they name none.
std::string usage_hint(CLI::App& app, const std::vector<std::string>& args);

// The known command nearest to `word` by edit distance, when one is near enough to be a slip
// of the keyboard (at most a third of its letters differ); empty otherwise.
std::string closest_command(CLI::App& app, std::string_view word);

}  // namespace shadecheck::cli
