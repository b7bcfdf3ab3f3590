// Baselines end to end: a known failure written with --write-baseline and accepted with
// --baseline; a fixed run reported, and failing under --strict-baseline; a new failure failing.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "program_copy.h"
#include "run_cli.h"

namespace shadecheck::test {
namespace {

TEST(CheckBaseline, AKnownFailureIsAcceptedAndAnythingElseIsNot) {
  const std::string name = "LightedCube";
  const std::string broken = copy_program(name, {scale_frag_colour(name, 0.99)});
  const std::string baseline = make_temp_dir() + "/baseline.txt";
  const CliRun written =
      run_cli({"check", broken, "--backend", "softpipe", "--write-baseline", baseline});
  EXPECT_EQ(written.exit_code, 1) << written.err;
  EXPECT_NE(read_file(baseline).find("\nLightedCube softpipe fail-tolerance\n"), std::string::npos)
      << read_file(baseline);

  const CheckRun accepted =
      check_with_json({broken, "--backend", "softpipe", "--baseline", baseline}, 0);
  const auto r = result_for(accepted.json, name, "softpipe");
  EXPECT_EQ(r["verdict"], "fail-tolerance");
  EXPECT_EQ(r["baseline"], "expected-fail");
  EXPECT_EQ(accepted.json["summary"]["failed"], 0);
  EXPECT_EQ(accepted.json["summary"]["baseline"]["expected_failures"], 1);
  EXPECT_NE(accepted.out.find("1 run: 0 passed, 0 failed, 1 expected to fail"), std::string::npos)
      << accepted.out;

  const std::string fixed = copy_program(name);
  const CheckRun passes =
      check_with_json({fixed, "--backend", "softpipe", "--baseline", baseline}, 0);
  EXPECT_EQ(result_for(passes.json, name, "softpipe")["baseline"], "unexpected-pass");
  check_with_json({fixed, "--backend", "softpipe", "--baseline", baseline, "--strict-baseline"}, 1);

  // Broken another way: fail-coverage, not the listed fail-tolerance.
  const std::string other =
      copy_program(name, {{".vert", "gl_Position = u_MvpMatrix * a_Position",
                           "gl_Position = u_MvpMatrix * vec4(a_Position.xyz * 1.2, 1.0)"}});
  check_with_json({other, "--backend", "softpipe", "--baseline", baseline}, 1);
}

TEST(CheckBaseline, AMalformedBaselineIsRefused) {
  const std::string baseline = make_temp_dir() + "/baseline.txt";
  write_file(baseline, "LightedCube softpipe\n");
  const CliRun run = run_cli(
      {"check", copy_program("LightedCube"), "--backend", "softpipe", "--baseline", baseline});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("baseline.txt:1:1: error: expected PROGRAM BACKEND VERDICT [baseline]"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace shadecheck::test
