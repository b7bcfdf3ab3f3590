#include "cli/help.h"

#include <algorithm>
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/pages.h"

namespace shadecheck::cli {

namespace {

// Edits (a letter inserted, removed, changed, or two neighbours swapped) from a to b.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

CLI::App* command_named(CLI::App& app, std::string_view name) {
  for (auto* command : app.get_subcommands({})) {
    if (command->get_name() == name) return command;
  }
  return nullptr;
}

// `help --man` and `help --completion bash|zsh`: the pages the package installs, rendered from
// this app so that they name the options the parser takes and no others.
std::optional<int> help_page(CLI::App& app, const std::vector<std::string>& args) {
  if (args.size() == 2 && args[1] == "--man") {
    std::cout << packaging::man_page(app);
    return kExitOk;
  }
  if (args.size() < 2 || args[1] != "--completion") return std::nullopt;
  const std::string shell = args.size() == 3 ? args[2] : "";
  if (shell == "bash" || shell == "zsh") {
    std::cout << (shell == "bash" ? packaging::bash_completion(app)
                                  : packaging::zsh_completion(app));
    return kExitOk;
  }
  std::cerr << "shadecheck: error: help --completion takes one shell: bash or zsh\n"
            << "Run 'shadecheck help' for the list of commands.\n";
  return kExitUsage;
}

int unknown_command(CLI::App& app, const std::string& word) {
  const std::string near = closest_command(app, word);
  std::cerr << fmt::format("shadecheck: error: '{}' is not a shadecheck command{}\n", word,
                           near.empty() ? "" : fmt::format("; did you mean '{}'?", near))
            << "Run 'shadecheck help' for the list of commands.\n";
  return kExitUsage;
}

}  // namespace

std::string closest_command(CLI::App& app, std::string_view word) {
  std::string best;
  std::size_t best_distance = 0;
  for (auto* command : app.get_subcommands({})) {
    const std::string& name = command->get_name();
    const std::size_t d = edit_distance(word, name);
    if (best.empty() || d < best_distance) {
      best = name;
      best_distance = d;
    }
  }
  if (best.empty() || best_distance * 3 > std::max(best.size(), word.size())) return {};
  return best;
}

std::optional<int> answer_before_parsing(CLI::App& app, const std::vector<std::string>& args) {
  if (args.empty() || args[0].starts_with("-")) return std::nullopt;
  if (args[0] == "help") {
    if (args.size() == 1) {
      std::cout << app.help();
      return kExitOk;
    }
    if (auto page = help_page(app, args)) return *page;
    if (args.size() > 2) {
      std::cerr << "shadecheck: error: help takes at most one command\n"
                << "Run 'shadecheck help' for the list of commands.\n";
      return kExitUsage;
    }
    if (auto* command = command_named(app, args[1])) {
      std::cout << command->help(app.get_name());
      return kExitOk;
    }
    return unknown_command(app, args[1]);
  }
  if (!command_named(app, args[0])) return unknown_command(app, args[0]);
  return std::nullopt;
}

std::string usage_hint(CLI::App& app, const std::vector<std::string>& args) {
  if (!args.empty() && command_named(app, args[0]))
    return fmt::format("Run 'shadecheck {} --help' for its options.\n", args[0]);
  return "Run 'shadecheck help' for the list of commands.\n";
}

}  // namespace shadecheck::cli
