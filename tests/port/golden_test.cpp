// Golden tests: every chapter program ported to every target by the CLI, as a user would run
// it, compared byte for byte with tests/port/golden/<target>/<file>. The CLI writes nothing
// unless all three checks passed (lint, glslang, the driver's compile and link in a context of
// the target's version), so exit 0 here is also the evidence that every port compiles and
// links on llvmpipe. SHADECHECK_UPDATE_GOLDEN=1 rewrites the goldens.
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "chapter.h"
#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;
const fs::path kGolden = fs::path(SHADECHECK_SOURCE_DIR) / "tests" / "port" / "golden";

struct TargetRun {
  CliRun run;
  std::string out_dir;
};

// One CLI run per target, all 18 shaders at once (as nine programs), shared by that target's cases.
const TargetRun& port_all(validator::PortTarget target) {
  static std::map<validator::PortTarget, TargetRun> runs;
  auto it = runs.find(target);
  if (it != runs.end()) return it->second;
  TargetRun r;
  r.out_dir = make_temp_dir();
  std::vector<std::string> args = {"port", "--target", std::string(validator::to_string(target)),
                                   "--out-dir", r.out_dir};
  for (const auto& stem : chapter_programs()) {
    args.push_back("shaders/" + stem + ".vert");
    args.push_back("shaders/" + stem + ".frag");
  }
  r.run = run_cli(args);
  return runs.emplace(target, std::move(r)).first->second;
}

class PortGolden : public ::testing::TestWithParam<PortCase> {};

TEST_P(PortGolden, MatchesGolden) {
  const auto& [target, stem] = GetParam();
  const TargetRun& r = port_all(target);
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  EXPECT_EQ(r.run.err, "");  // no warnings either: the chapter's shaders port cleanly
  for (const char* ext : {".vert", ".frag"}) {
    const std::string file = stem + ext;
    const fs::path golden = kGolden / validator::to_string(target) / file;
    const std::string actual = read_file((fs::path(r.out_dir) / file).string());
    ASSERT_FALSE(actual.empty()) << "no port written for " << file;
    if (updating_goldens()) {
      fs::create_directories(golden.parent_path());
      write_file(golden.string(), actual);
    }
    EXPECT_EQ(read_file(golden.string()), actual) << "golden: " << golden;
  }
}

INSTANTIATE_TEST_SUITE_P(Chapter, PortGolden, ::testing::ValuesIn(all_port_cases()),
                         port_case_test_name);

// Standard output carries the same text as the file, for one shader and for a program.
TEST(PortOutput, StdoutEqualsFile) {
  const TargetRun& r = port_all(validator::PortTarget::Glsl330);
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  const CliRun one = run_cli({"port", "--target", "glsl330", "shaders/LightedCube.frag"});
  EXPECT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, read_file(r.out_dir + "/LightedCube.frag"));
  const CliRun both =
      run_cli({"port", "-t", "glsl330", "shaders/LightedCube.vert", "shaders/LightedCube.frag"});
  EXPECT_EQ(both.exit_code, 0) << both.err;
  EXPECT_EQ(both.out, read_file(r.out_dir + "/LightedCube.vert") +
                          read_file(r.out_dir + "/LightedCube.frag"));
}

// -o writes exactly what standard output shows.
TEST(PortOutput, OutputFile) {
  const std::string dir = make_temp_dir();
  const CliRun written = run_cli(
      {"port", "--target", "essl100", "shaders/PointLightedSphere.frag", "-o", dir + "/s.frag"});
  ASSERT_EQ(written.exit_code, 0) << written.err;
  EXPECT_EQ(written.out, "");
  const CliRun shown = run_cli({"port", "--target", "essl100", "shaders/PointLightedSphere.frag"});
  EXPECT_EQ(read_file(dir + "/s.frag"), shown.out);
}

// -O ports pass every check too (re-lint, glslang, interface, driver), for every target:
// spirv-opt's ES 1.00 loops are what the re-lint is there for.
class PortOptimised : public ::testing::TestWithParam<validator::PortTarget> {};

TEST_P(PortOptimised, PassesEveryCheck) {
  std::vector<std::string> args = {"port", "-O", "--target",
                                   std::string(validator::to_string(GetParam()))};
  for (const auto& stem : chapter_programs()) {
    args.push_back("shaders/" + stem + ".vert");
    args.push_back("shaders/" + stem + ".frag");
  }
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("by shadecheck"), std::string::npos);
  EXPECT_NE(run.out.find("(-O)"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Chapter, PortOptimised, ::testing::ValuesIn(all_targets()),
                         target_test_name);

}  // namespace
}  // namespace shadecheck::test
