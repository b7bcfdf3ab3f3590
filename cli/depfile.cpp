#include "cli/depfile.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "cli/input_list.h"

namespace shadecheck::cli {

void add_depfile_options(CLI::App* command, DepfileArgs& args) {
  command->add_flag("-M", args.only,
                    "Write the make rule of the files the shader is made from, and nothing else "
                    "(to standard output, or -MF's file)");
  command->add_flag("--MD", args.beside,
                    "Also write that rule, to -MF's file or the output's name with .d (also -MD)");
  command->add_option("--MF", args.file, "The file -M or -MD writes (also -MF)");
  command->add_option("--MT", args.target,
                      "The rule's target (also -MT; default: the output file)");
}

void add_lint_depfile_options(CLI::App* command, DepfileArgs& args) {
  command->add_flag("-M", args.only,
                    "Write a make rule for each file, of the files it was read from (with its "
                    "#includes), and lint nothing (to standard output, or -MF's file)");
  command->add_flag("--MD", args.beside,
                    "Lint, and also write those rules to -MF's file (also -MD)");
  command->add_option("--MF", args.file, "The file -M or -MD writes (also -MF)");
  command->add_option("--MT", args.target,
                      "The target of every rule (also -MT; default: the linted file's name with "
                      ".lint, a stamp file)");
}

std::optional<std::string> respell_depfile_word(std::string_view word) {
  if (word == "-MD" || word == "-MF" || word == "-MT") return "-" + std::string(word);
  return std::nullopt;
}

std::optional<std::string> make_escaped(std::string_view path) {
  if (path.find_first_of("\r\n") != std::string_view::npos) return std::nullopt;
  std::string out;
  std::size_t backslashes = 0;
  for (const char c : path) {
    if (c == ' ' || c == '\t') {
      // make reads "\\ " as one backslash and an escaped space.
      out.append(backslashes + 1, '\\');
    } else if (c == '#') {
      out += '\\';
    } else if (c == '$') {
      out += '$';
    }
    out += c;
    backslashes = c == '\\' ? backslashes + 1 : 0;
  }
  return out;
}

std::vector<std::string> source_files(const validator::SourceFile& source) {
  std::vector<std::string> files;
  auto add = [&](const std::string& file) {
    if (file == kStandardInputName || file == "<command line>") return;
    if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
  };
  if (!source.origin) {
    add(source.path);
    return files;
  }
  // The file the shader was found in first, then the included files as the runs meet them.
  add(source.origin->files[source.origin->start.file]);
  for (const auto& run : source.origin->runs) add(source.origin->files[run.file]);
  return files;
}

std::optional<std::string> make_rule(const std::string& target,
                                     const std::vector<std::string>& deps, Diagnostics& diags) {
  auto escaped_target = make_escaped(target);
  if (!escaped_target) {
    diags.error(target, 0, 0, "input", "a make rule cannot name a target with a line break");
    return std::nullopt;
  }
  std::string rule = *escaped_target + ":";
  for (std::size_t i = 0; i < deps.size(); ++i) {
    const std::string& dep = deps[i];
    auto escaped = make_escaped(dep);
    if (!escaped) {
      diags.error(dep, 0, 0, "input", "a make rule cannot name a file with a line break");
      return std::nullopt;
    }
    rule += (i == 0 ? " " : " \\\n  ") + *escaped;
  }
  return rule + "\n";
}

std::string default_depfile(const std::string& output) {
  return std::filesystem::path(output).replace_extension(".d").string();
}

}  // namespace shadecheck::cli
