// The folders the commands write (check, tradeoff and extremes --report, port --out-dir): a
// command replaces only a folder that is new, empty or its own output, refuses one holding a
// user's file (exit 2, the file intact) unless --force, and touches nothing beside it.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

// A fresh folder holding the chapter's LightedCube program, which passes on llvmpipe.
std::string one_program() {
  const std::string dir = make_temp_dir();
  for (const char* ext : {".vert", ".frag", ".scene.toml"})
    fs::copy_file(fs::path(SHADECHECK_SOURCE_DIR) / "shaders" / (std::string("LightedCube") + ext),
                  fs::path(dir) / (std::string("LightedCube") + ext));
  return dir;
}

CliRun check_into(const std::string& programs, const std::string& report, bool force = false) {
  std::vector<std::string> args{"check", programs, "--backend", "llvmpipe", "--report", report};
  if (force) args.emplace_back("--force");
  return run_cli(args);
}

TEST(OutputDir, AReportFolderHoldingAUsersFileIsRefusedAndTheFileKept) {
  const std::string dir = one_program();
  const std::string report = dir + "/report";
  fs::create_directory(report);
  write_file(report + "/notes.txt", "mine\n");
  write_file(dir + "/beside.txt", "also mine\n");
  const auto run = check_into(dir, report);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(
      run.err.find(
          report +
          ": error: refusing to replace this folder: it holds 1 entry that shadecheck did "
          "not write (notes.txt), and check --report replaces the folder whole; name a new or "
          "empty folder, or pass --force to replace it and everything in it [output-dir]"),
      std::string::npos)
      << run.err;
  EXPECT_EQ(run.err.find("runs:"), std::string::npos)
      << "refused before anything was drawn: " << run.err;
  EXPECT_EQ(read_file(report + "/notes.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(report + "/index.md"));
  EXPECT_EQ(read_file(dir + "/beside.txt"), "also mine\n");
}

TEST(OutputDir, ForceReplacesAFolderHoldingAUsersFile) {
  const std::string dir = one_program();
  const std::string report = dir + "/report";
  fs::create_directory(report);
  write_file(report + "/notes.txt", "mine\n");
  const auto run = check_into(dir, report, true);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_FALSE(fs::exists(report + "/notes.txt"));
  EXPECT_TRUE(fs::exists(report + "/index.md"));
  const std::string marker = read_file(report + "/.shadecheck-output");
  EXPECT_NE(marker.find("command: check --report\n"), std::string::npos) << marker;
  EXPECT_NE(marker.find("file: index.md\n"), std::string::npos) << marker;
  EXPECT_NE(marker.find("file: LightedCube.llvmpipe.error.png\n"), std::string::npos) << marker;
}

// A marked folder is replaced, run after run, and nothing beside it is touched; a file the user
// adds to it later is not the command's and stops the next run.
TEST(OutputDir, ASecondRunReplacesItsOwnOutputButNotAFileAddedToIt) {
  const std::string dir = one_program();
  const std::string report = dir + "/report";
  write_file(dir + "/beside.txt", "mine\n");
  ASSERT_EQ(check_into(dir, report).exit_code, 0);
  write_file(report + "/stale.png", "");  // as if listed: the marker says so
  std::string marker = read_file(report + "/.shadecheck-output");
  write_file(report + "/.shadecheck-output", marker + "file: stale.png\n");
  const auto second = check_into(dir, report);
  EXPECT_EQ(second.exit_code, 0) << second.err;
  EXPECT_FALSE(fs::exists(report + "/stale.png"));  // what the earlier run listed goes
  EXPECT_TRUE(fs::exists(report + "/index.md"));
  EXPECT_EQ(read_file(dir + "/beside.txt"), "mine\n");
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find("staging"), std::string::npos) << e.path();

  write_file(report + "/mine.md", "kept\n");
  const auto third = check_into(dir, report);
  EXPECT_EQ(third.exit_code, 2) << third.err;
  EXPECT_NE(third.err.find("(mine.md)"), std::string::npos) << third.err;
  EXPECT_EQ(read_file(report + "/mine.md"), "kept\n");
}

TEST(OutputDir, AnEmptyFolderIsUsedAndAFileIsNotReplaced) {
  const std::string dir = one_program();
  fs::create_directory(dir + "/empty");
  EXPECT_EQ(check_into(dir, dir + "/empty").exit_code, 0);
  EXPECT_TRUE(fs::exists(dir + "/empty/index.md"));
  write_file(dir + "/plain", "a file\n");
  const auto run = check_into(dir, dir + "/plain", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("plain: error: is a file, not a folder"), std::string::npos) << run.err;
  EXPECT_EQ(read_file(dir + "/plain"), "a file\n");
}

TEST(OutputDir, AJsonFileInsideTheReportFolderIsRefused) {
  const std::string dir = one_program();
  const auto run = run_cli({"check", dir, "--backend", "llvmpipe", "--report", dir + "/report",
                            "--json", dir + "/report/results.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--json names a file inside the --report folder"), std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(dir + "/report"));
}

// The studies are refused before they measure anything, so these cost no drawing.
TEST(OutputDir, TradeoffAndExtremesRefuseAFolderHoldingAUsersFile) {
  const std::string dir = make_temp_dir();
  write_file(dir + "/notes.txt", "mine\n");
  const auto tradeoff = run_cli({"tradeoff", "--report", dir});
  EXPECT_EQ(tradeoff.exit_code, 2);
  EXPECT_NE(tradeoff.err.find("tradeoff --report replaces the folder whole"), std::string::npos)
      << tradeoff.err;
  const auto extremes = run_cli({"extremes", "--report", dir});
  EXPECT_EQ(extremes.exit_code, 2);
  EXPECT_NE(extremes.err.find("extremes --report replaces the folder whole"), std::string::npos)
      << extremes.err;
  EXPECT_EQ(read_file(dir + "/notes.txt"), "mine\n");
}

// port --out-dir shares its folder: it writes only its ports, overwrites only what it wrote.
TEST(OutputDir, PortOverwritesOnlyTheFilesItWrote) {
  const std::string out = make_temp_dir();
  write_file(out + "/LightedCube.vert", "a user's shader\n");
  write_file(out + "/other.txt", "mine\n");
  const std::vector<std::string> port{"port",
                                      "shaders/LightedCube.vert",
                                      "shaders/LightedCube.frag",
                                      "--target",
                                      "glsl330",
                                      "--out-dir",
                                      out};
  const auto refused = run_cli(port);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(
      refused.err.find(
          out + "/LightedCube.vert: error: refusing to overwrite this file: port --out-dir did "
                "not write it"),
      std::string::npos)
      << refused.err;
  EXPECT_EQ(read_file(out + "/LightedCube.vert"), "a user's shader\n");
  EXPECT_FALSE(fs::exists(out + "/LightedCube.frag"));  // all or nothing

  std::vector<std::string> forced = port;
  forced.emplace_back("--force");
  ASSERT_EQ(run_cli(forced).exit_code, 0);
  EXPECT_NE(read_file(out + "/LightedCube.vert").find("#version 330"), std::string::npos);
  const std::string marker = read_file(out + "/.shadecheck-output");
  EXPECT_NE(marker.find("file: LightedCube.frag\nfile: LightedCube.vert\n"), std::string::npos)
      << marker;

  const auto again = run_cli(port);  // its own files now: no --force needed
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_file(out + "/other.txt"), "mine\n");
}

}  // namespace
}  // namespace shadecheck::test
