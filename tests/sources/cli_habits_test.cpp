// The command line as people use it: help, a mistyped command or flag, standard input named
// for an editor, colour on a terminal only, and make rules of the files a module is made from.
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

const std::string kCli = SHADECHECK_CLI;

// `command` run by sh, with the CLI's path in $SC.
CliRun shell(const std::string& command, const std::string& cwd = SHADECHECK_SOURCE_DIR) {
  return run_command({"sh", "-c", "SC='" + kCli + "'; " + command}, cwd);
}

TEST(Help, HelpNamesTheCommandsAndEachCommandsOptions) {
  const auto all = run_cli({"help"});
  EXPECT_EQ(all.exit_code, 0);
  EXPECT_NE(all.out.find("lint"), std::string::npos);
  EXPECT_NE(all.out.find("compile"), std::string::npos);
  const auto lint = run_cli({"help", "lint"});
  EXPECT_EQ(lint.exit_code, 0);
  EXPECT_NE(lint.out.find("--no-source"), std::string::npos);
  EXPECT_EQ(lint.out, run_cli({"lint", "--help"}).out);
  const auto unknown = run_cli({"help", "lnit"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("'lnit' is not a shadecheck command; did you mean 'lint'?"),
            std::string::npos)
      << unknown.err;
}

TEST(Help, AnUnknownCommandIsNamedWithTheClosestKnownOne) {
  const auto run = run_cli({"valdate", "shaders"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "shadecheck: error: 'valdate' is not a shadecheck command; did you mean 'validate'?\n"
            "Run 'shadecheck help' for the list of commands.\n");
  // Nothing near enough: no guess.
  const auto far = run_cli({"frobnicate"});
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
}

TEST(Help, AWrongFlagPointsAtThatCommandsHelp) {
  const auto run = run_cli({"lint", "--frobnicate", "shaders/LightedCube.vert"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--frobnicate"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("Run 'shadecheck lint --help' for its options."), std::string::npos)
      << run.err;
  const auto none = run_cli({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("Run 'shadecheck help' for the list of commands."), std::string::npos);
}

TEST(StandardInput, StdinFilenameNamesItAndGivesItsStage) {
  const auto run = shell(
      "printf 'void main() { gl_FragColor = vec4(1.0); }\\n' | \"$SC\" lint --no-source "
      "--stdin-filename src/flat.frag -");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("src/flat.frag:1:1: warning:"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("<stdin>"), std::string::npos) << run.err;
  // -S wins over the name's extension: as a vertex shader it must write gl_Position.
  const auto forced = shell(
      "printf 'void main() { gl_FragColor = vec4(1.0); }\\n' | \"$SC\" lint --no-source -S vert "
      "--stdin-filename src/flat.frag -");
  EXPECT_EQ(forced.err.find("missing-default-precision"), std::string::npos) << forced.err;
}

TEST(StandardInput, AMarkerCommentGivesTheStage) {
  const auto marked = shell(
      "printf '// glsl: fragment\\nprecision mediump float;\\nvoid main() { gl_FragColor = "
      "vec4(1.0) }\\n' | \"$SC\" lint --no-source -");
  EXPECT_EQ(marked.exit_code, 1) << marked.err;
  EXPECT_NE(marked.err.find("<stdin>:3:"), std::string::npos) << marked.err;
  const auto unmarked = shell("printf 'void main() {}\\n' | \"$SC\" lint --no-source -");
  EXPECT_EQ(unmarked.exit_code, 2);
  EXPECT_NE(unmarked.err.find("--stdin-filename"), std::string::npos) << unmarked.err;
}

TEST(StandardInput, CompileReadsIt) {
  const std::string dir = make_temp_dir();
  const auto run =
      shell("cat shaders/LightedCube.frag | \"$SC\" compile -S frag - -o '" + dir + "/out.spv'");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(std::filesystem::file_size(dir + "/out.spv") > 20);
}

// Runs the CLI with standard error on a terminal and returns what the terminal showed.
std::string on_terminal(const std::vector<std::string>& args, const char* no_color) {
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (pid == 0) {
    if (no_color)
      ::setenv("NO_COLOR", no_color, 1);
    else
      ::unsetenv("NO_COLOR");
    ::setenv("TERM", "xterm", 1);
    if (::chdir(SHADECHECK_SOURCE_DIR) != 0) ::_exit(127);
    std::vector<char*> argv{const_cast<char*>(kCli.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(kCli.c_str(), argv.data());
    ::_exit(127);
  }
  std::string seen;
  char buffer[4096];
  for (ssize_t n; (n = ::read(master, buffer, sizeof buffer)) > 0;) seen.append(buffer, n);
  ::close(master);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return seen;
}

TEST(Colour, OnATerminalUnlessNoColorOrNotATerminal) {
  const std::vector<std::string> lint{"lint", "tests/sources/samples/LightedCube.js"};
  EXPECT_NE(on_terminal(lint, nullptr).find("\x1b[1;35mwarning"), std::string::npos);
  EXPECT_EQ(on_terminal(lint, "1").find("\x1b["), std::string::npos);
  // An empty NO_COLOR is as if unset (no-color.org).
  EXPECT_NE(on_terminal(lint, "").find("\x1b["), std::string::npos);
  auto never = lint;
  never.push_back("--color=never");
  EXPECT_EQ(on_terminal(never, nullptr).find("\x1b["), std::string::npos);
  // Not a terminal: plain, unless asked.
  EXPECT_EQ(run_cli(lint).err.find("\x1b["), std::string::npos);
  auto always = lint;
  always.push_back("--color=always");
  EXPECT_NE(run_cli(always).err.find("\x1b[1;35mwarning"), std::string::npos);
  // The other commands that print diagnostics take it too.
  EXPECT_NE(run_cli({"validate", "--color=always", "shaders/errata"}).err.find("\x1b[1;31merror"),
            std::string::npos);
  EXPECT_EQ(run_cli({"validate", "shaders/errata"}).err.find("\x1b["), std::string::npos);
}

class Depfile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = make_temp_dir();
    std::filesystem::create_directories(dir_ + "/my chunks");
    write_file(dir_ + "/my chunks/lambert #1$.glsl",
               "float lambert(vec3 n) { return max(dot(vec3(0.0, 0.0, 1.0), n), 0.0); }\n");
    write_file(dir_ + "/lit.frag",
               "#extension GL_GOOGLE_include_directive : enable\n"
               "precision mediump float;\n"
               "#include \"my chunks/lambert #1$.glsl\"\n"
               "#if 0\n#include \"absent.glsl\"\n#endif\n"
               "varying vec3 v_Normal;\n"
               "void main() { gl_FragColor = vec4(vec3(lambert(v_Normal)), 1.0); }\n");
  }
  std::string dir_;
};

TEST_F(Depfile, MWritesTheRuleWithPathsEscapedForMake) {
  const auto run = run_cli({"compile", "-M", "lit.frag", "-o", "lit.spv"}, dir_);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "lit.spv: lit.frag \\\n  my\\ chunks/lambert\\ \\#1$$.glsl\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/lit.spv"));  // -M makes nothing else
}

TEST_F(Depfile, MDWritesBesideTheModuleAndMakeAndNinjaReadIt) {
  const auto run =
      run_cli({"compile", "lit.frag", "-o", "lit.spv", "-MD", "-MT", "out/lit.spv"}, dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_TRUE(std::filesystem::exists(dir_ + "/lit.d"));
  EXPECT_EQ(read_file(dir_ + "/lit.d").substr(0, 13), "out/lit.spv: ");
  // make finds every prerequisite the rule names: a wrongly escaped name would be a file that
  // does not exist, and make would stop with "No rule to make target".
  write_file(dir_ + "/Makefile", "out/lit.spv:\n\t@echo made\ninclude lit.d\n");
  const auto make = run_command({"make", "-s", "-B", "out/lit.spv"}, dir_);
  EXPECT_EQ(make.exit_code, 0) << make.err;
  EXPECT_EQ(make.out, "made\n");
  // The same rule unescaped names files that are not there, and make refuses it.
  write_file(dir_ + "/lit.d", "out/lit.spv: lit.frag my chunks/lambert #1$.glsl\n");
  EXPECT_NE(run_command({"make", "-s", "-B", "out/lit.spv"}, dir_).exit_code, 0);
  // ninja reads the same file as a gcc depfile; after one build, touching the included file
  // makes it dirty again.
  write_file(dir_ + "/build.ninja",
             "rule sc\n  command = " + kCli +
                 " compile $in -o $out -MD -MF $out.d\n  depfile = $out.d\n  deps = gcc\n"
                 "build lit.spv: sc lit.frag\n");
  ASSERT_EQ(run_command({"ninja"}, dir_).exit_code, 0);
  EXPECT_NE(run_command({"ninja", "-n"}, dir_).out.find("no work to do"), std::string::npos);
  std::filesystem::last_write_time(
      dir_ + "/my chunks/lambert #1$.glsl",
      std::filesystem::last_write_time(dir_ + "/lit.spv") + std::chrono::seconds(5));
  EXPECT_EQ(run_command({"ninja", "-n"}, dir_).out.find("no work to do"), std::string::npos);
}

TEST_F(Depfile, NothingIsWrittenWhenTheShaderCannotBeRead) {
  write_file(dir_ + "/bad.frag",
             "#extension GL_GOOGLE_include_directive : enable\n#include \"absent.glsl\"\n");
  const auto run = run_cli({"compile", "bad.frag", "-o", "bad.spv", "-M", "-MF", "bad.d"}, dir_);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("absent.glsl"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/bad.d"));
  const auto without_output = run_cli({"compile", "lit.frag"}, dir_);
  EXPECT_EQ(without_output.exit_code, 2);
  EXPECT_NE(without_output.err.find("-o FILE"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck::test
