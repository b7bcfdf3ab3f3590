// Every command docs/sources.md shows ("    $ shadecheck ...") is run, and its output and exit
// status compared with what the page says, so that the page cannot drift from the tool.
#include <sstream>

#include <gtest/gtest.h>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

struct Example {
  std::vector<std::string> args;
  std::string expected;  // standard error then standard output, as a terminal shows them
  std::optional<int> exit_code;
};

std::vector<std::string> words(const std::string& command) {
  std::vector<std::string> out;
  std::istringstream in(command);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::vector<Example> examples(const std::string& page) {
  std::vector<Example> found;
  std::istringstream in(page);
  bool in_output = false;
  bool expect_status = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("    ")) {
      in_output = false;
      continue;
    }
    const std::string body = line.substr(4);
    if (body.starts_with("$ shadecheck ")) {
      auto args = words(body.substr(13));
      found.push_back({args, "", std::nullopt});
      in_output = true;
    } else if (body == "$ echo $?") {
      expect_status = true;
      in_output = false;
    } else if (expect_status && !found.empty()) {
      found.back().exit_code = std::stoi(body);
      expect_status = false;
    } else if (in_output) {
      found.back().expected += body + "\n";
    }
  }
  return found;
}

TEST(SourcesDoc, ExamplesAreReproduced) {
  const auto list = examples(read_file(SHADECHECK_SOURCE_DIR "/docs/sources.md"));
  ASSERT_GE(list.size(), 6u);
  for (const auto& example : list) {
    const auto run = run_cli(example.args);
    std::string command;
    for (const auto& a : example.args) command += " " + a;
    EXPECT_EQ(run.err + run.out, example.expected) << "shadecheck" << command;
    ASSERT_TRUE(example.exit_code) << "shadecheck" << command << ": no exit status shown";
    EXPECT_EQ(run.exit_code, *example.exit_code) << "shadecheck" << command;
  }
}

}  // namespace
}  // namespace shadecheck::test
