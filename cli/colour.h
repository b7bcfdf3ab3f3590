// Whether diagnostics are written in colour: --color=auto (the default) colours them when the
// stream they go to is a terminal and NO_COLOR is unset or empty (https://no-color.org) and
// TERM is not "dumb"; always and never say so whatever the environment.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace shadecheck::cli {

void add_colour_option(CLI::App* command, std::string& mode);

// `mode` is auto, always or never; `fd` the stream the diagnostics are written to.
bool wants_colour(const std::string& mode, int fd);
// The same from what was found: whether fd is a terminal, and NO_COLOR's and TERM's values
// (null when unset).
bool wants_colour(const std::string& mode, bool terminal, const char* no_color, const char* term);

}  // namespace shadecheck::cli
