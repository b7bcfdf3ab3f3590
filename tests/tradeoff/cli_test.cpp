// `shadecheck tradeoff` and `shadecheck advise` as a user runs them: exit codes, files, messages.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

const std::string kSphere = "shaders/PointLightedSphere.scene.toml";

// A sweep's JSON made by hand: four configurations of the sphere at 400 px.
std::string results_file() {
  nlohmann::json points = nlohmann::json::array();
  const auto add = [&](const char* evaluation, const char* precision, int divisions, double ms,
                       double max_error) {
    points.push_back(
        {{"study", "PointLightedSphere"},
         {"program", evaluation == std::string("per-vertex") ? "PointLightedSphere"
                                                             : "PointLightedSphere_perFragment"},
         {"evaluation", evaluation},
         {"precision", precision},
         {"backend", "llvmpipe"},
         {"geometry", "sphere"},
         {"divisions", divisions},
         {"canvas", 400},
         {"spirv_opt", nullptr},
         {"measured", true},
         {"mean_abs_error", max_error / 100},
         {"max_abs_error", max_error},
         {"p99_abs_error", max_error / 10},
         {"share_over_one_step", 0.0},
         {"ms_per_frame", ms},
         {"ms_spread", 0.01},
         {"vertices", (divisions + 1) * (divisions + 1)},
         {"fragments", 50000}});
  };
  add("per-vertex", "mediump", 16, 1.0, 0.16);
  add("per-vertex", "mediump", 64, 3.0, 0.018);
  add("per-fragment", "highp", 64, 4.0, 0.0172);
  add("per-fragment", "highp", 256, 50.0, 0.00135);
  const std::string path = make_temp_dir() + "/results.json";
  write_file(path, nlohmann::json{{"points", points}}.dump());
  return path;
}

TEST(Advise, AnswersWithTheCheapestConfigurationWithinTheTarget) {
  const auto run =
      run_cli({"advise", "--scene", kSphere, "--max-error", "5", "--results", results_file()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  // 5 steps is 0.0196: per-vertex at 64 divisions (3 ms, 0.018) is the first on the front within
  // it.
  EXPECT_NE(
      run.out.find(
          "cheapest within max error <= 0.0196 (5): per-vertex mediump, llvmpipe, 64 divisions"),
      std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("(over the target)"), std::string::npos)
      << "the faster point it passed over";
}

TEST(Advise, TakesAbsoluteTargetsAndOtherMetrics) {
  const auto results = results_file();
  const auto absolute =
      run_cli({"advise", "--scene", kSphere, "--max-error", "0.002abs", "--results", results});
  EXPECT_EQ(absolute.exit_code, 0) << absolute.err;
  EXPECT_NE(absolute.out.find("per-fragment highp, llvmpipe, 256 divisions"), std::string::npos)
      << absolute.out;
  const auto p99 = run_cli({"advise", "--scene", kSphere, "--max-error", "0.002abs", "--metric",
                            "p99", "--results", results});
  EXPECT_EQ(p99.exit_code, 0) << p99.err;
  EXPECT_NE(p99.out.find("per-vertex mediump, llvmpipe, 64 divisions"), std::string::npos)
      << p99.out;
}

TEST(Advise, RefusesAnImpossibleTargetWithExit1) {
  const auto run = run_cli(
      {"advise", "--scene", kSphere, "--max-error", "0.0001abs", "--results", results_file()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(
      run.out.find("no configuration of PointLightedSphere at 400 px reaches max error <= 0.0001"),
      std::string::npos)
      << run.out;
  EXPECT_NE(
      run.out.find("the most accurate measured is per-fragment highp, llvmpipe, 256 divisions"),
      std::string::npos);
}

TEST(Advise, BadInputIsExit2) {
  const auto results = results_file();
  for (const auto& target : {"abc", "-1", "1.5ulp", ""}) {
    const auto run =
        run_cli({"advise", "--scene", kSphere, "--max-error", target, "--results", results});
    EXPECT_EQ(run.exit_code, 2) << target;
    EXPECT_NE(run.err.find("is not an error target"), std::string::npos) << run.err;
  }
  EXPECT_EQ(
      run_cli({"advise", "--scene", "shaders/NoSuch.scene.toml", "--max-error", "1"}).exit_code, 2);
  EXPECT_EQ(run_cli({"advise", "--scene", kSphere}).exit_code, 2);  // --max-error is required
  const std::string not_json = make_temp_dir() + "/bad.json";
  write_file(not_json, "{ not json");
  const auto bad =
      run_cli({"advise", "--scene", kSphere, "--max-error", "1", "--results", not_json});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("it is not JSON"), std::string::npos) << bad.err;
  // Results for another picture hold nothing to advise on.
  const auto cube = run_cli({"advise", "--scene", "shaders/PointLightedCube.scene.toml",
                             "--max-error", "1", "--results", results});
  EXPECT_EQ(cube.exit_code, 2);
  EXPECT_NE(cube.err.find("no configuration of PointLightedCube at 400 px was measured"),
            std::string::npos);
}

TEST(Advise, MeasuresWhenGivenNoResults) {
  const auto run =
      run_cli({"advise", "--scene", kSphere, "--max-error", "8", "--canvas", "100", "--backend",
               "llvmpipe", "--divisions", "4,16,64", "--frames", "3", "--no-port"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("cheapest within max error"), std::string::npos) << run.out;
  EXPECT_EQ(run.err.find('\r'), std::string::npos)
      << "no progress line when stderr is not a terminal";
}

TEST(Tradeoff, WritesJsonAndAReport) {
  const std::string dir = make_temp_dir();
  const auto run = run_cli({"tradeoff", "--scene", kSphere, "--backend", "llvmpipe", "--divisions",
                            "4,16", "--canvas", "100", "--frames", "3", "--no-port", "--json",
                            dir + "/t.json", "--report", dir + "/report"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const auto doc = nlohmann::json::parse(read_file(dir + "/t.json"));
  EXPECT_EQ(doc["points"].size(), 2u * 3u);
  EXPECT_TRUE(doc.contains("machine"));
  EXPECT_TRUE(fs::exists(dir + "/report/index.md"));
  EXPECT_TRUE(fs::exists(dir + "/report/results.json"));
  EXPECT_GT(fs::file_size(dir + "/report/tradeoff-PointLightedSphere-100.png"), 1000u);
  EXPECT_NE(read_file(dir + "/report/index.md").find("## PointLightedSphere at 100 px"),
            std::string::npos);
  EXPECT_EQ(run.err.find('\r'), std::string::npos);
}

TEST(Tradeoff, BadInputIsExit2) {
  EXPECT_EQ(run_cli({"tradeoff", "--scene", "shaders/NoSuch.scene.toml"}).exit_code, 2);
  EXPECT_EQ(run_cli({"tradeoff", "--backend", "swiftshader"}).exit_code, 2);
  EXPECT_EQ(run_cli({"tradeoff", "--divisions", "1"}).exit_code, 2);
  const auto unwritable =
      run_cli({"tradeoff", "--scene", kSphere, "--backend", "llvmpipe", "--divisions", "4",
               "--canvas", "64", "--frames", "1", "--no-port", "--json", "/proc/no/such/t.json"});
  EXPECT_EQ(unwritable.exit_code, 2);
}

}  // namespace
}  // namespace shadecheck::test
