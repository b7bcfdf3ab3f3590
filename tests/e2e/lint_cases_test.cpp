// Golden tests: for every WebGL rule, a shader that breaks it and one that stays just inside it.
// Each case's exact diagnostics are in <case>.expected; SHADECHECK_UPDATE_GOLDEN=1 rewrites them.
// Cases in a folder named for a target (webgl1/, webgl2/, gles3/) are linted with --target set
// to it; the others with lint's default, which takes the GLSL ES version from the source.
#include <filesystem>

#include <gtest/gtest.h>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;
const fs::path kCases = fs::path(SHADECHECK_SOURCE_DIR) / "tests" / "lint_cases";

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kCases)) {
    const auto ext = entry.path().extension();
    if (ext == ".vert" || ext == ".frag") names.push_back(entry.path().filename().string());
  }
  for (const char* target : {"webgl1", "webgl2", "gles3"}) {
    for (const auto& entry : fs::directory_iterator(kCases / target)) {
      const auto ext = entry.path().extension();
      if (ext == ".vert" || ext == ".frag")
        names.push_back(std::string(target) + "/" + entry.path().filename().string());
    }
  }
  for (const auto& entry : fs::directory_iterator(kCases / "link")) {
    if (entry.path().extension() == ".vert")
      names.push_back("link/" + entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> lint_args(const std::string& name) {
  if (name.starts_with("link/")) {
    const std::string stem = "tests/lint_cases/" + name;
    return {"lint", "--link", stem + ".vert", stem + ".frag"};
  }
  if (const auto slash = name.find('/'); slash != std::string::npos)
    return {"lint", "--target", name.substr(0, slash), "tests/lint_cases/" + name};
  return {"lint", "tests/lint_cases/" + name};
}

class LintCase : public ::testing::TestWithParam<std::string> {};

TEST_P(LintCase, MatchesGoldenDiagnostics) {
  const std::string name = GetParam();
  const CliRun run = run_cli(lint_args(name));
  const std::string golden = (kCases / (name + ".expected")).string();
  const std::string actual = run.err + "exit " + std::to_string(run.exit_code) + "\n";
  if (updating_goldens()) write_file(golden, actual);
  EXPECT_EQ(read_file(golden), actual) << "golden: " << golden;
  // The names say what a case must do; the goldens pin the exact lines.
  if (name.find(".ok.") != std::string::npos || name.ends_with("-ok")) {
    EXPECT_EQ(run.exit_code, 0) << run.err;
  } else if (name.find(".bad.") != std::string::npos &&
             name.find("missing-precision") == std::string::npos &&
             name.find("unclamped") == std::string::npos &&
             name.find("unnormalized") == std::string::npos &&
             name.find("normal-matrix") == std::string::npos &&
             name.find("unused") == std::string::npos) {
    EXPECT_EQ(run.exit_code, 1) << run.err;
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(WebGLRules, LintCase, ::testing::ValuesIn(case_names()), test_name);

// The warnings-only cases fail under -Werror, which is how CI gates on them.
TEST(LintWarnings, FailUnderWerror) {
  for (const char* name :
       {"missing-precision.bad.frag", "unclamped-dot.bad.vert", "unnormalized-normal.bad.frag",
        "normal-matrix.bad.vert", "unused.bad.vert"}) {
    const CliRun run = run_cli({"lint", "-Werror", std::string("tests/lint_cases/") + name});
    EXPECT_EQ(run.exit_code, 1) << name << "\n" << run.err;
  }
}

}  // namespace
}  // namespace shadecheck::test
