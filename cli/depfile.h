// -M, -MD, -MF FILE and -MT TARGET: the files a shader was made from, as a make rule that
// GNU make and ninja (deps = gcc) read, so that a build remakes the module when an included
// file changes.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "report/diagnostic.h"
#include "validator/source.h"

namespace shadecheck::cli {

struct DepfileArgs {
  bool only = false;    // -M: the rule on standard output (or -MF's file), nothing else made
  bool beside = false;  // -MD: the rule as well as the output, in -MF's file or OUTPUT.d
  std::string file;     // -MF
  std::string target;   // -MT; the output file when not given
  bool wanted() const { return only || beside; }
};

// The options, and the spellings with one dash (-MD, -MF, -MT) that the parser takes with two.
void add_depfile_options(CLI::App* command, DepfileArgs& args);
std::optional<std::string> respell_depfile_word(std::string_view word);
// lint's: one rule a linted file, whose target is -MT or the file's name with ".lint".
void add_lint_depfile_options(CLI::App* command, DepfileArgs& args);

// A path written for make: a space or tab after a backslash run doubles the run and is escaped,
// '#' is escaped, '$' doubled (as gcc writes them). nullopt for a path with a line break, which
// make cannot read.
std::optional<std::string> make_escaped(std::string_view path);

// The files `source` was read from: its own (or the JavaScript or HTML file it was found in)
// and every file #include read, each once, in the order first read. Standard input, which is
// no file, and the command line's -D text are left out.
std::vector<std::string> source_files(const validator::SourceFile& source);

// "TARGET: DEP DEP ...\n" with every path escaped; nullopt after an "input" error for a path
// make cannot read.
std::optional<std::string> make_rule(const std::string& target,
                                     const std::vector<std::string>& deps, Diagnostics& diags);

// The file -MD writes to without -MF: the output with its extension replaced by .d.
std::string default_depfile(const std::string& output);

}  // namespace shadecheck::cli
