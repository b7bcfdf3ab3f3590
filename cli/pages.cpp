#include "cli/pages.h"

#include <sstream>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace shadecheck::packaging {

namespace {

// One option as the pages show it, read from CLI11's own record of it.
struct OptionEntry {
  std::vector<std::string> names;    // "-S", "--stage"
  std::string value;                 // "TEXT", "UINT"; empty for a flag
  std::vector<std::string> choices;  // an IsMember check's values
  std::string description;
  bool repeatable = false;
};

struct CommandEntry {
  std::string name;
  std::string description;
  std::vector<OptionEntry> options;
  std::vector<OptionEntry> positionals;  // names holds the one name CLI11 gives it
};

OptionEntry entry_of(const CLI::Option& option) {
  OptionEntry entry;
  for (const auto& s : option.get_snames()) entry.names.push_back("-" + s);
  for (const auto& l : option.get_lnames()) entry.names.push_back("--" + l);
  if (option.get_positional()) entry.names = {option.get_name()};
  entry.description = option.get_description();
  entry.repeatable = option.get_items_expected_max() > 1;
  // CLI11 writes the type and its checks as one name: "TEXT:{vert,frag}", "UINT:UINT in [1 - 8]";
  // a flag has none, and its help shows none.
  const std::string type = option.get_type_name();
  if (option.get_type_size() == 0 || type.empty()) return entry;
  entry.value = type.substr(0, type.find(':'));
  if (entry.value.empty()) entry.value = "VALUE";
  const auto open = type.find('{');
  const auto close = type.find('}', open);
  if (open != std::string::npos && close != std::string::npos) {
    std::istringstream list(type.substr(open + 1, close - open - 1));
    for (std::string choice; std::getline(list, choice, ',');) entry.choices.push_back(choice);
  }
  return entry;
}

std::vector<OptionEntry> options_of(const CLI::App& app) {
  std::vector<OptionEntry> options;
  for (const CLI::Option* option : app.get_options()) {
    if (!option->get_positional() && !option->get_group().empty())
      options.push_back(entry_of(*option));
  }
  return options;
}

std::vector<CommandEntry> commands_of(const CLI::App& app) {
  std::vector<CommandEntry> commands;
  for (const CLI::App* command : app.get_subcommands({})) {
    CommandEntry entry{command->get_name(), command->get_description(), options_of(*command), {}};
    for (const CLI::Option* option : command->get_options()) {
      if (option->get_positional()) entry.positionals.push_back(entry_of(*option));
    }
    commands.push_back(std::move(entry));
  }
  // `help` is answered before the parser runs (cli/help.cpp), so CLI11 does not know it.
  CommandEntry help{"help", "The commands, or one command's options (as COMMAND --help)", {}, {}};
  help.positionals.push_back({{"command"}, "", {}, "The command whose options to print", false});
  help.options.push_back({{"--man"}, "", {}, "Print this manual page in roff", false});
  help.options.push_back(
      {{"--completion"}, "SHELL", {"bash", "zsh"}, "Print the completion script for SHELL", false});
  commands.push_back(std::move(help));
  return commands;
}

std::string summary_of(const CLI::App& app) {
  std::string summary = app.get_description();
  if (summary.starts_with(app.get_name() + ": ")) summary.erase(0, app.get_name().size() + 2);
  return summary;
}

// roff text: a backslash is written \e, a hyphen that starts a word (an option) \-, and a line
// that would start with a control character is guarded with \&.
std::string roff(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\') {
      out += "\\e";
    } else if (c == '-' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '-' ||
                            text[i - 1] == '(' || text[i - 1] == '\'')) {
      out += "\\-";
    } else {
      out += c;
    }
  }
  if (!out.empty() && (out.front() == '.' || out.front() == '\'')) out.insert(0, "\\&");
  return out;
}

std::string roff_option(const OptionEntry& option) {
  std::string line;
  for (const auto& name : option.names)
    line += fmt::format("{}\\fB{}\\fR", line.empty() ? "" : ", ", roff(name));
  if (!option.value.empty()) line += fmt::format(" \\fI{}\\fR", roff(option.value));
  if (option.repeatable) line += " ...";
  std::string text = roff(option.description);
  if (!option.choices.empty()) {
    text += ". One of:";
    for (std::size_t i = 0; i < option.choices.size(); ++i)
      text += fmt::format("{} {}", i == 0 ? "" : ",", roff(option.choices[i]));
  }
  return fmt::format(".TP\n{}\n{}\n", line, text);
}

// Words for the shell scripts: the names CLI11 parses, each once.
std::string words_of(const std::vector<OptionEntry>& options) {
  std::string words;
  for (const auto& option : options) {
    for (const auto& name : option.names) words += (words.empty() ? "" : " ") + name;
  }
  return words;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// A zsh _arguments description: inside single quotes and square brackets.
std::string zsh_text(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '\'')
      out += "'\\''";
    else if (c == '[' || c == ']' || c == '\\' || c == ':')
      out += std::string("\\") + c;
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string man_page(const CLI::App& app) {
  std::string page = fmt::format(
      ".TH SHADECHECK 1 \"\" \"shadecheck {}\" \"User Commands\"\n"
      ".SH NAME\nshadecheck \\- {}\n"
      ".SH SYNOPSIS\n.B shadecheck\n.I command\n.RI [ options ]\n.RI [ files ...]\n.br\n"
      ".B shadecheck help\n.RI [ command ]\n.br\n.B shadecheck \\-\\-version\n"
      ".SH DESCRIPTION\n"
      "shadecheck lints GLSL ES shaders under the WebGL rules, compiles them to validated "
      "SPIR\\-V, ports them to other GLSL versions, and checks numerically what they draw on "
      "Mesa against a CPU reference.\n"
      "Diagnostics go to standard error, documents and tables to standard output.\n"
      ".SH OPTIONS\n",
      SHADECHECK_VERSION, roff(summary_of(app)));
  for (const auto& option : options_of(app)) page += roff_option(option);
  page += ".SH COMMANDS\n";
  for (const auto& command : commands_of(app)) {
    page += fmt::format(".SS {}\n.B shadecheck {}\n", command.name, command.name);
    if (!command.options.empty()) page += ".RI [ options ]\n";
    for (const auto& positional : command.positionals)
      page +=
          fmt::format(".I {}{}\n", positional.names.front(), positional.repeatable ? " ..." : "");
    page += fmt::format(".PP\n{}.\n", roff(command.description));
    for (const auto& positional : command.positionals) {
      page += fmt::format(".TP\n\\fI{}\\fR\n{}\n", positional.names.front(),
                          roff(positional.description));
    }
    for (const auto& option : command.options) page += roff_option(option);
  }
  page +=
      ".SH EXIT STATUS\n"
      ".TP\n0\nNothing to report.\n"
      ".TP\n1\nFindings: errors, warnings under \\-Werror, or a failed check.\n"
      ".TP\n2\nA usage error, or input the command could not use.\n"
      ".SH ENVIRONMENT\n"
      ".TP\n.B NO_COLOR\nWhen set, the text diagnostics are not coloured.\n"
      ".TP\n.B CI\nWhen set to anything but false or 0, no progress line is written.\n"
      ".TP\n.B GITHUB_ACTIONS\nWhen true, diagnostics are also written as workflow commands.\n"
      ".SH FILES\n"
      ".TP\n.I /usr/share/doc/shadecheck/\nThe guides and the reference of each command.\n"
      ".SH SEE ALSO\n"
      ".BR glslangValidator (1),\n.BR spirv\\-val (1),\n.BR spirv\\-opt (1),\n"
      ".BR spirv\\-cross (1)\n";
  return page;
}

std::string bash_completion(const CLI::App& app) {
  const auto commands = commands_of(app);
  std::vector<std::string> names;
  for (const auto& command : commands) names.push_back(command.name);
  std::string script = fmt::format(
      "# bash completion for shadecheck {0}, written by 'shadecheck help --completion bash'\n"
      "_shadecheck() {{\n"
      "  local cur=\"${{COMP_WORDS[COMP_CWORD]}}\" prev=\"${{COMP_WORDS[COMP_CWORD-1]}}\"\n"
      "  local command=\"\" i options=\"\"\n"
      "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
      "    case \"${{COMP_WORDS[i]}}\" in -*) ;; *) command=\"${{COMP_WORDS[i]}}\"; break ;; "
      "esac\n"
      "  done\n"
      "  if [[ -z $command ]]; then\n"
      "    COMPREPLY=($(compgen -W \"{1} {2}\" -- \"$cur\"))\n"
      "    return\n"
      "  fi\n"
      "  case \"$command\" in\n",
      SHADECHECK_VERSION, joined(names), words_of(options_of(app)));
  for (const auto& command : commands) {
    script +=
        fmt::format("    {})\n      options=\"{}\"\n", command.name, words_of(command.options));
    std::string values;
    for (const auto& option : command.options) {
      if (option.choices.empty()) continue;
      std::string patterns;
      for (const auto& name : option.names) patterns += (patterns.empty() ? "" : "|") + name;
      values += fmt::format("        {}) COMPREPLY=($(compgen -W \"{}\" -- \"$cur\")); return ;;\n",
                            patterns, joined(option.choices));
    }
    if (!values.empty()) script += "      case \"$prev\" in\n" + values + "      esac\n";
    if (command.name == "help" && !command.positionals.empty()) {
      script += fmt::format(
          "      [[ $cur != -* ]] && COMPREPLY=($(compgen -W \"{}\" -- \"$cur\")) && return\n",
          joined(names));
    }
    script += "      ;;\n";
  }
  script +=
      "  esac\n"
      "  if [[ $cur == -* ]]; then\n"
      "    COMPREPLY=($(compgen -W \"$options\" -- \"$cur\"))\n"
      "  else\n"
      "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
      "  fi\n"
      "}\n"
      "complete -o filenames -o bashdefault -F _shadecheck shadecheck\n";
  return script;
}

std::string zsh_completion(const CLI::App& app) {
  const auto commands = commands_of(app);
  std::vector<std::string> names;
  for (const auto& command : commands) names.push_back(command.name);
  auto spec = [](const OptionEntry& option, const std::string& name) {
    std::string group;
    if (option.repeatable) {
      group = "*";
    } else if (option.names.size() > 1) {
      group = "(" + joined(option.names) + ")";
    }
    std::string s = fmt::format("'{}{}[{}]", group, name, zsh_text(option.description));
    if (!option.value.empty()) {
      s += ":" + zsh_text(option.value) + ":";
      s += option.choices.empty() ? "_files" : "(" + joined(option.choices) + ")";
    }
    return s + "'";
  };
  std::string script = fmt::format(
      "#compdef shadecheck\n"
      "# zsh completion for shadecheck {}, written by 'shadecheck help --completion zsh'\n"
      "_shadecheck() {{\n"
      "  local -a commands\n"
      "  commands=(\n",
      SHADECHECK_VERSION);
  for (const auto& command : commands) {
    std::string text;
    for (const char c : command.description)
      text += c == '\'' ? std::string("'\\''") : std::string(1, c);
    script += fmt::format("    '{}:{}'\n", command.name, text);
  }
  script +=
      "  )\n"
      "  if (( CURRENT == 2 )); then\n"
      "    if [[ $PREFIX == -* ]]; then\n"
      "      _arguments";
  for (const auto& option : options_of(app)) {
    for (const auto& name : option.names) script += " \\\n        " + spec(option, name);
  }
  script +=
      "\n    else\n"
      "      _describe -t commands 'shadecheck command' commands\n"
      "    fi\n"
      "    return\n"
      "  fi\n"
      "  local command=$words[2]\n"
      "  shift words\n"
      "  (( CURRENT-- ))\n"
      "  case $command in\n";
  for (const auto& command : commands) {
    script += fmt::format("    ({})\n      _arguments -s", command.name);
    for (const auto& option : command.options) {
      for (const auto& name : option.names) script += " \\\n        " + spec(option, name);
    }
    if (command.name == "help")
      script += fmt::format(" \\\n        '1:command:({})'", joined(names));
    else if (!command.positionals.empty())
      script += " \\\n        '*:file:_files'";
    script += "\n      ;;\n";
  }
  script +=
      "  esac\n"
      "}\n"
      "_shadecheck \"$@\"\n";
  return script;
}

}  // namespace shadecheck::packaging
