// GitHub Actions workflow commands, line by line as the runner parses them
// ("::error file={name},line={line},col={col},title={title}::{message}").
#include <cstdlib>
#include <optional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "report/github_annotations.h"
#include "run_cli.h"

namespace shadecheck::test {
namespace {

// Sets or clears GITHUB_ACTIONS for one test and restores it after: these tests may run in
// GitHub Actions themselves.
class GithubActionsEnv {
 public:
  explicit GithubActionsEnv(const char* value) {
    if (const char* old = std::getenv("GITHUB_ACTIONS")) saved_ = old;
    if (value)
      ::setenv("GITHUB_ACTIONS", value, 1);
    else
      ::unsetenv("GITHUB_ACTIONS");
  }
  ~GithubActionsEnv() {
    if (saved_)
      ::setenv("GITHUB_ACTIONS", saved_->c_str(), 1);
    else
      ::unsetenv("GITHUB_ACTIONS");
  }

 private:
  std::optional<std::string> saved_;
};

const std::vector<std::string> kFiles = {"lint", "tests/lint_cases/unused.bad.vert",
                                         "tests/lint_cases/packing-uniforms.bad.frag"};
const std::string kAnnotations =
    "::warning "
    "file=tests/lint_cases/unused.bad.vert,line=1,col=16,title=unused-attribute::attribute "
    "'a_Color' is "
    "declared but never used\n"
    "::warning file=tests/lint_cases/unused.bad.vert,line=2,col=14,title=unused-uniform::uniform "
    "'u_Unused' is "
    "declared but never used\n"
    "::warning file=tests/lint_cases/unused.bad.vert,line=3,col=14,title=unused-varying::varying "
    "'v_Never' is "
    "declared but never written\n"
    "::error file=tests/lint_cases/packing-uniforms.bad.frag,title=webgl-packing-uniforms::the "
    "fragment shader's "
    "uniforms do not fit in 16 vectors under the packing rules of GLSL ES 1.00 Appendix A section "
    "7\n";

TEST(GithubAnnotations, PrintedToStdoutInGithubActions) {
  const auto plain = [] {
    GithubActionsEnv env(nullptr);
    return run_cli(kFiles);
  }();
  GithubActionsEnv env("true");
  const auto run = run_cli(kFiles);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, kAnnotations);
  EXPECT_EQ(run.err, plain.err);  // the normal output is unchanged
  EXPECT_EQ(plain.out, "");
}

TEST(GithubAnnotations, OnlyWhenGithubActionsIsTrue) {
  GithubActionsEnv env("false");
  EXPECT_EQ(run_cli(kFiles).out, "");
}

// Beside a document on stdout they go to stderr, which the runner reads too.
TEST(GithubAnnotations, KeepMachineFormatsParseable) {
  GithubActionsEnv env("true");
  for (const char* format : {"json", "sarif", "codequality"}) {
    std::vector<std::string> args = {"lint", "--format", format};
    args.insert(args.end(), kFiles.begin() + 1, kFiles.end());
    const auto run = run_cli(args);
    EXPECT_TRUE(nlohmann::json::accept(run.out)) << format;
    EXPECT_EQ(run.err, kAnnotations) << format;
  }
}

TEST(GithubAnnotations, ValidateAnnotatesToo) {
  GithubActionsEnv env("true");
  const std::string dir = make_temp_dir();
  write_file(dir + "/A.vert",
             "attribute vec4 a_P;\nuniform vec3 u_X;\nvoid main() { gl_Position = a_P; }\n");
  write_file(dir + "/A.frag",
             "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n");
  const auto in_dir = run_cli({"validate", "."}, dir);
  EXPECT_EQ(in_dir.exit_code, 0) << in_dir.err;
  // Standard output carries the table of programs, with the annotations beside it.
  EXPECT_EQ(in_dir.out,
            "A                                  ok    (0 errors, 1 warning)\n"
            "::warning file=A.vert,line=2,col=14,title=unused-uniform::uniform 'u_X' is declared "
            "but never used\n"
            "1 program: 1 passed lint and SPIR-V validation, 0 failed\n");
}

TEST(GithubAnnotations, EscapedAsTheRunnerUnescapes) {
  const Diagnostic d{Severity::Error, "odd,name:1.frag",          2, 3,
                     "glsl-compile",  "100% wrong\r\nsecond line"};
  EXPECT_EQ(github_annotation(d),
            "::error file=odd%2Cname%3A1.frag,line=2,col=3,title=glsl-compile::100%25 "
            "wrong%0D%0Asecond line");
  EXPECT_EQ(github_annotation({Severity::Note, "", 0, 0, "", "about nothing"}),
            "::notice::about nothing");
  EXPECT_EQ(github_annotation({Severity::Warning, "a.vert", 0, 5, "r", "m"}),
            "::warning file=a.vert,title=r::m");
}

}  // namespace
}  // namespace shadecheck::test
