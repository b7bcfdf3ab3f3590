// lint over what a CI hands it: one file that crashes, hangs or exhausts the front end costs
// only itself; any --jobs gives the same output; directories, @FILE lists and standard input
// are inputs; memory does not grow with the number of files.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

const std::string kGood = "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n";
const std::string kBad = "precision mediump float;\nvoid main() { gl_FragColor = vec3(1.0); }\n";

std::string lint_cases() {
  return (fs::path(SHADECHECK_SOURCE_DIR) / "tests" / "lint_cases").string();
}

// Three files: a good one, the shader glslang 12 crashes on, a bad one.
std::string crash_corpus() {
  const std::string dir = make_temp_dir();
  write_file(dir + "/a.frag", kGood);
  write_file(dir + "/b.frag", read_file(lint_cases() + "/front-end-crash.bad.frag"));
  write_file(dir + "/c.frag", kBad);
  return dir;
}

TEST(LintAtScale, TheRealFrontEndCrashCostsOnlyItsFile) {
  const std::string dir = crash_corpus();
  const CliRun run = run_cli({"lint", "a.frag", "b.frag", "c.frag"}, dir);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("b.frag: error: the GLSL front end crashed on this file (signal 11, "
                         "SIGSEGV) [front-end-crash]"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("c.frag:2:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("3 files checked: 2 errors, 0 warnings"), std::string::npos) << run.err;
  // In order: the crash's line comes before c.frag's.
  EXPECT_LT(run.err.find("b.frag:"), run.err.find("c.frag:"));
}

TEST(LintAtScale, EachWorkerFaultHasItsOwnDiagnostic) {
  const std::string dir = make_temp_dir();
  for (const char* name :
       {"ok1.frag", "segv.frag", "ok2.frag", "hang.frag", "oom.frag", "ok3.frag"}) {
    write_file(dir + "/" + name, kGood);
  }
  for (const std::string kind : {"segv", "hang", "oom"}) {
    const CliRun run =
        run_command({"env", "SHADECHECK_TEST_WORKER_FAULT=" + kind + ":" + kind + ".frag",
                     SHADECHECK_CLI, "lint", "--file-timeout", kind == "hang" ? "1" : "60",
                     "ok1.frag", "segv.frag", "ok2.frag", "hang.frag", "oom.frag", "ok3.frag"},
                    dir);
    EXPECT_EQ(run.exit_code, 1) << kind << ": " << run.err;
    const std::string rule = kind == "segv"   ? "front-end-crash"
                             : kind == "hang" ? "front-end-timeout"
                                              : "front-end-out-of-memory";
    EXPECT_NE(run.err.find(kind + ".frag: error: "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("[" + rule + "]"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("6 files checked: 1 error, 0 warnings"), std::string::npos) << run.err;
  }
}

TEST(LintAtScale, OutputIsTheSameForEveryNumberOfJobs) {
  const CliRun one = run_cli({"lint", "--jobs", "1", "--format", "json", "tests/lint_cases"});
  ASSERT_FALSE(one.out.empty()) << one.err;
  const auto parsed = nlohmann::json::parse(one.out);
  EXPECT_GT(parsed["diagnostics"].size(), 30u);
  EXPECT_GT(parsed["summary"]["files"].get<int>(), 40);
  for (const char* jobs : {"2", "3", "7"}) {
    const CliRun many = run_cli({"lint", "--jobs", jobs, "--format", "json", "tests/lint_cases"});
    EXPECT_EQ(many.out, one.out) << "--jobs " << jobs;
    EXPECT_EQ(many.exit_code, one.exit_code);
  }
  const CliRun text1 = run_cli({"lint", "--jobs", "1", "tests/lint_cases"});
  const CliRun text3 = run_cli({"lint", "--jobs", "3", "tests/lint_cases"});
  EXPECT_EQ(text1.err, text3.err);
}

// Files go to the workers many at a time; a worker that dies in the middle of them must cost
// only the file it was on, and each other file must be reported once, in order, for any --jobs.
TEST(LintAtScale, AWorkerFaultAmongManyFilesCostsOnlyItsFile) {
  const std::string dir = make_temp_dir();
  for (int i = 0; i < 300; ++i) {
    write_file(fmt::format("{}/f{:03}.frag", dir, i), i % 5 == 0 ? kBad : kGood);
  }
  std::string first;
  for (const char* jobs : {"1", "2", "3"}) {
    const CliRun run =
        run_command({"env", "SHADECHECK_TEST_WORKER_FAULT=segv:f123.frag", SHADECHECK_CLI, "lint",
                     "--jobs", jobs, "--format", "json", dir});
    EXPECT_EQ(run.exit_code, 1) << run.err;
    const auto parsed = nlohmann::json::parse(run.out);
    EXPECT_EQ(parsed["summary"]["files"], 300);
    std::vector<std::string> files, expected;
    for (const auto& d : parsed["diagnostics"]) files.push_back(d["file"]);
    for (int i = 0; i < 300; ++i) {
      if (i % 5 == 0 || i == 123) expected.push_back(fmt::format("{}/f{:03}.frag", dir, i));
    }
    EXPECT_EQ(files, expected) << "--jobs " << jobs;
    EXPECT_EQ(parsed["diagnostics"][25]["rule"], "front-end-crash") << "--jobs " << jobs;
    if (first.empty()) first = run.out;
    EXPECT_EQ(run.out, first) << "--jobs " << jobs;
  }
}

TEST(LintAtScale, StreamedDocumentsAreWholeDocuments) {
  for (const char* format : {"json", "sarif", "codequality"}) {
    const CliRun run = run_cli({"lint", "--format", format, "tests/lint_cases"});
    nlohmann::json parsed;
    ASSERT_NO_THROW(parsed = nlohmann::json::parse(run.out)) << format << "\n"
                                                             << run.out.substr(0, 400);
    const auto& items = std::string(format) == "json"    ? parsed["diagnostics"]
                        : std::string(format) == "sarif" ? parsed["runs"][0]["results"]
                                                         : parsed;
    EXPECT_GT(items.size(), 30u) << format;
  }
  const CliRun none = run_cli({"lint", "--format", "json", "shaders/LightedCube.vert"});
  EXPECT_EQ(nlohmann::json::parse(none.out)["diagnostics"], nlohmann::json::array());
}

TEST(LintAtScale, DirectoriesListsAndStandardInput) {
  const std::string dir = make_temp_dir();
  fs::create_directories(dir + "/sub/deeper");
  write_file(dir + "/top.frag", kGood);
  write_file(dir + "/sub/deeper/bad.frag", kBad);
  write_file(dir + "/sub/notes.txt", "not a shader");
  write_file(dir + "/sub/extra.glsl", kBad);
  const CliRun tree = run_cli({"lint", dir});
  EXPECT_EQ(tree.exit_code, 1);
  EXPECT_NE(tree.err.find("2 files checked: 1 error"), std::string::npos) << tree.err;
  const CliRun included = run_cli({"lint", "-S", "frag", "--include", "*.glsl", dir});
  EXPECT_NE(included.err.find("3 files checked: 2 errors"), std::string::npos) << included.err;

  write_file(dir + "/list.txt", dir + "/top.frag\n\n" + dir + "/sub/deeper/bad.frag\n");
  const CliRun listed = run_cli({"lint", "@" + dir + "/list.txt"});
  EXPECT_NE(listed.err.find("2 files checked: 1 error"), std::string::npos) << listed.err;
  const CliRun no_list = run_cli({"lint", "@" + dir + "/absent.txt", dir + "/top.frag"});
  EXPECT_EQ(no_list.exit_code, 2);
  EXPECT_NE(no_list.err.find("absent.txt: error: cannot open the file list [input]"),
            std::string::npos)
      << no_list.err;
  EXPECT_NE(no_list.err.find("1 file checked"), std::string::npos) << no_list.err;

  write_file(dir + "/in.txt", kBad);
  const CliRun piped =
      run_command({"sh", "-c", fmt::format("'{}' lint -S frag - < in.txt", SHADECHECK_CLI)}, dir);
  EXPECT_EQ(piped.exit_code, 1);
  EXPECT_NE(piped.err.find("<stdin>:2:"), std::string::npos) << piped.err;
  const CliRun no_stage =
      run_command({"sh", "-c", fmt::format("'{}' lint - < in.txt", SHADECHECK_CLI)}, dir);
  EXPECT_EQ(no_stage.exit_code, 2);
  EXPECT_NE(no_stage.err.find("give -S vert or -S frag"), std::string::npos) << no_stage.err;
}

// The peak resident memory of `shadecheck lint DIR` and every process it waited for, in KiB.
long peak_kib_of_lint(const std::string& dir) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(SHADECHECK_CLI, SHADECHECK_CLI, "lint", "--jobs", "2", dir.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  return usage.ru_maxrss;
}

TEST(LintAtScale, MemoryDoesNotGrowWithTheNumberOfFiles) {
  const std::string small = make_temp_dir(), large = make_temp_dir();
  auto fill = [](const std::string& dir, int count) {
    for (int i = 0; i < count; ++i) {
      write_file(fmt::format("{}/s{:05}.frag", dir, i),
                 fmt::format("precision mediump float;\nuniform vec4 u{};\nvoid main() {{ "
                             "gl_FragColor = u{} * {}.0; }}\n",
                             i, i, i % 7));
    }
  };
  fill(small, 100);
  // More than a directory's batch of names (4096), so that the search reads it twice.
  fill(large, 5000);
  const long small_peak = peak_kib_of_lint(small);
  const long large_peak = peak_kib_of_lint(large);
  EXPECT_LT(large_peak, small_peak * 11 / 10)
      << small_peak << " KiB at 100 files, " << large_peak << " KiB at 5000";
  EXPECT_LT(large_peak, 100 * 1024);
  const CliRun run = run_cli({"lint", "--format", "json", large});
  const auto parsed = nlohmann::json::parse(run.out);
  EXPECT_EQ(parsed["summary"]["files"], 5000);
  // Each file once, in sorted order across the batches: the uniforms name the files.
  const CliRun listed = run_cli({"reflect", "--format", "json", large});
  const auto shaders = nlohmann::json::parse(listed.out)["shaders"];
  ASSERT_EQ(shaders.size(), 5000u);
  for (std::size_t i = 0; i < shaders.size(); ++i) {
    ASSERT_EQ(shaders[i]["file"], fmt::format("{}/s{:05}.frag", large, i));
  }
}

}  // namespace
}  // namespace shadecheck::test

namespace shadecheck::test {
namespace {

// The check reads each program's shaders with glslang in its own process; the shader glslang
// crashes on must cost only its program there too.
TEST(CheckAtScale, AFrontEndCrashCostsOnlyItsProgram) {
  const std::string dir = make_temp_dir();
  const std::string shaders = std::string(SHADECHECK_SOURCE_DIR) + "/shaders";
  for (const char* file : {"LightedCube.vert", "LightedCube.frag", "LightedCube.scene.toml"}) {
    write_file(dir + "/" + file, read_file(shaders + "/" + file));
  }
  std::string scene = read_file(shaders + "/LightedCube.scene.toml");
  const auto at = scene.find("vertex = \"LightedCube.vert\"");
  ASSERT_NE(at, std::string::npos);
  scene.replace(at, std::string("vertex = \"LightedCube.vert\"").size(), "vertex = \"Crash.vert\"");
  write_file(dir + "/Crash.scene.toml", scene);
  write_file(dir + "/Crash.vert", read_file(lint_cases() + "/front-end-crash.bad.frag"));
  const CliRun run =
      run_cli({"check", dir, "--backend", "softpipe", "--json", dir + "/results.json"});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("Crash.scene.toml: error: the GLSL front end crashed on this program's "
                         "shaders (signal 11, "
                         "SIGSEGV) [front-end-crash]"),
            std::string::npos)
      << run.err;
  const auto results = nlohmann::json::parse(read_file(dir + "/results.json"));
  ASSERT_EQ(results["results"].size(), 1u) << results.dump(2).substr(0, 400);
  EXPECT_EQ(results["results"][0]["program"], "LightedCube");
  EXPECT_EQ(results["results"][0]["verdict"], "pass");
}

}  // namespace
}  // namespace shadecheck::test
