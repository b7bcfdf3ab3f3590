#include "cli/colour.h"

#include <unistd.h>

#include <cstdlib>
#include <string_view>

namespace shadecheck::cli {

void add_colour_option(CLI::App* command, std::string& mode) {
  command
      ->add_option("--color", mode,
                   "Colour the diagnostics: auto (on a terminal, unless NO_COLOR is set), always "
                   "or never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->default_str("auto");
}

bool wants_colour(const std::string& mode, bool terminal, const char* no_color, const char* term) {
  if (mode == "always") return true;
  if (mode == "never") return false;
  if (no_color != nullptr && *no_color != '\0') return false;
  if (term != nullptr && std::string_view(term) == "dumb") return false;
  return terminal;
}

bool wants_colour(const std::string& mode, int fd) {
  return wants_colour(mode, ::isatty(fd) == 1, std::getenv("NO_COLOR"), std::getenv("TERM"));
}

}  // namespace shadecheck::cli
