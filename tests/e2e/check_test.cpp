// The conformance check end to end: real OSMesa backends, the real reference, the real CLI.
#include <filesystem>
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

nlohmann::json run_check_json(const std::vector<std::string>& extra, int expected_exit,
                              std::string* err = nullptr) {
  const std::string json = make_temp_dir() + "/results.json";
  std::vector<std::string> args = {"check"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back("--json");
  args.push_back(json);
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.exit_code, expected_exit) << run.err;
  if (err) *err = run.err;
  return nlohmann::json::parse(read_file(json));
}

TEST(Check, EveryChapterProgramPassesOnBothBackends) {
  const auto j = run_check_json({"shaders", "--backend", "all"}, 0);
  ASSERT_EQ(j["results"].size(), 18u);
  // Each program once on each backend: a program missing from the results is a failure.
  std::set<std::pair<std::string, std::string>> runs, expected;
  for (const auto& e : fs::directory_iterator(fs::path(SHADECHECK_SOURCE_DIR) / "shaders")) {
    const std::string file = e.path().filename().string();
    if (!file.ends_with(".scene.toml")) continue;
    for (const char* backend : {"llvmpipe", "softpipe"})
      expected.emplace(file.substr(0, file.size() - std::string(".scene.toml").size()), backend);
  }
  for (const auto& r : j["results"])
    runs.emplace(r["program"].get<std::string>(), r["backend"].get<std::string>());
  EXPECT_EQ(runs, expected);
  for (const auto& r : j["results"]) {
    EXPECT_EQ(r["verdict"], "pass")
        << r["program"] << " on " << r["backend"] << ": " << r["reason"];
    EXPECT_EQ(r["coverage_mismatches"], 0) << r["program"];
    EXPECT_GT(r["pixels_compared"].get<int>(), 30000) << r["program"];
    for (const char* field :
         {"program", "backend", "verdict", "pixels_compared", "coverage_mismatches",
          "pixels_out_of_tolerance", "max_abs_error", "max_ulp_error", "run"}) {
      EXPECT_TRUE(r.contains(field)) << field;
    }
    EXPECT_FALSE(r["run"]["renderer"].get<std::string>().empty());
  }
}

// glCullFace reaches the backend and the reference's rasterizer culls the same triangles: with
// front faces culled, or a mirrored cube with back faces culled, the far faces show, and their
// colours differ from the near faces' (tests/check/culling_test.cpp shows that would fail).
TEST(Check, CulledScenesPassOnBothBackends) {
  const auto j = run_check_json({"tests/culling_cases", "--backend", "all"}, 0);
  ASSERT_EQ(j["results"].size(), 4u);
  for (const auto& r : j["results"]) {
    EXPECT_EQ(r["verdict"], "pass")
        << r["program"] << " on " << r["backend"] << ": " << r["reason"];
    EXPECT_EQ(r["coverage_mismatches"], 0) << r["program"];
    EXPECT_GT(r["pixels_compared"].get<int>(), 5000) << r["program"];
  }
}

// At a silhouette corner two faces are closer in depth than fp32 arithmetic orders: llvmpipe
// keeps the face the reference's depth test rejects there, and GL allows it. Judged against the
// face it kept, the pixel passes; the broken programs of tests/check_cases still fail everywhere.
TEST(Check, ADepthOrderTieIsJudgedAgainstTheFaceTheBackendKept) {
  const auto j = run_check_json({"tests/depth_tie_cases", "--backend", "llvmpipe"}, 0);
  ASSERT_EQ(j["results"].size(), 1u);
  const auto& r = j["results"][0];
  EXPECT_EQ(r["verdict"], "pass") << r["reason"];
  EXPECT_EQ(r["depth_order_ties"], 1);
  EXPECT_EQ(r["pixels_out_of_tolerance"], 0);
}

// Correct generated programs at the edges of what the bounds decide (tests/generated_cases):
// edges within the window positions' derived error of a pixel centre, where llvmpipe covers one
// or two pixels the reference's own rasterisation does not (or the other way round), which GL
// allows; and silhouettes seen edge-on, where normalize's operand has a large but far from total
// error and the triangles' attribute planes are steep. Each passes on both backends, every pixel
// with a finite bound, and the JSON counts what was taken.
TEST(Check, GeneratedProgramsAtTheEdgesOfTheBoundsPass) {
  const auto j = run_check_json({"tests/generated_cases", "--backend", "all"}, 0);
  ASSERT_EQ(j["results"].size(), 24u);
  std::size_t taken_on_llvmpipe = 0;
  for (const auto& r : j["results"]) {
    EXPECT_EQ(r["verdict"], "pass")
        << r["program"] << " on " << r["backend"] << ": " << r["reason"];
    EXPECT_EQ(r["coverage_mismatches"], 0) << r["program"];
    EXPECT_EQ(r["pixels_unbounded"], 0) << r["program"];
    EXPECT_LE(r["undecided_taken"].get<std::size_t>(), r["undecided_pixels"].get<std::size_t>())
        << r["program"];
    EXPECT_LE(r["undecided_pixels"].get<std::size_t>(), 64u)
        << r["program"] << " on " << r["backend"];
    if (r["backend"] == "llvmpipe") taken_on_llvmpipe += r["undecided_taken"].get<std::size_t>();
  }
  EXPECT_GE(taken_on_llvmpipe, 9u);
}

// llvmpipe runs mediump at 10 mantissa bits only with F16C; without it (or with the CPU caps
// overridden) it runs mediump in fp32, and its own canaries say so.
TEST(Check, MediumpRunsAsFp16OnLlvmpipeAndTheReportSaysSo) {
  const auto j = run_check_json({"shaders", "--backend", "llvmpipe"}, 0);
  int found = 0;
  for (const auto& r : j["results"]) {
    if (r["program"] != "PointLightedSphere_perFragment") continue;
    ++found;
    if (r["run"]["fragment_precision"]["measured_mantissa_bits"]["mediump"] != 10)
      GTEST_SKIP() << "llvmpipe runs mediump in fp32 on this CPU";
    EXPECT_EQ(r["precision"]["fragment_declared"], "mediump");
    EXPECT_EQ(r["precision"]["fragment_model"], "fp16");
    // fp16 arithmetic leaves errors far above fp32's, and the fp16 model's own error is of the
    // same order: the declared precision explains the distance from exact.
    const double backend = r["max_abs_error"].get<double>();
    const double model = r["precision_model_vs_exact"]["max_abs_error"].get<double>();
    EXPECT_GT(backend, 1e-4);
    EXPECT_GT(model, backend / 10);
    EXPECT_LT(model, backend * 10);
  }
  EXPECT_EQ(found, 1) << "PointLightedSphere_perFragment has no llvmpipe result";
}

struct BrokenCase {
  const char* name;
  const char* diagnosis;  // what the reason must say the image matches instead
};

class BrokenShader : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenShader, FailsOnBothBackendsWithAReason) {
  const auto& c = GetParam();
  const auto j =
      run_check_json({std::string("tests/check_cases/") + c.name, "--backend", "all"}, 1);
  ASSERT_EQ(j["results"].size(), 2u);
  for (const auto& r : j["results"]) {
    EXPECT_EQ(r["verdict"], "fail-tolerance") << r["backend"] << ": " << r["reason"];
    EXPECT_GT(r["pixels_out_of_tolerance"].get<int>(), 100);
    EXPECT_NE(r["reason"].get<std::string>().find(c.diagnosis), std::string::npos) << r["reason"];
  }
}

INSTANTIATE_TEST_SUITE_P(
    DeliberatelyBroken, BrokenShader,
    ::testing::Values(BrokenCase{"clamp_dropped", "the clamp at 0 dropped"},
                      BrokenCase{"normal_matrix_skipped", "the normal matrix skipped"},
                      BrokenCase{"light_flipped", "the light direction flipped"},
                      BrokenCase{"normalize_forgotten",
                                 "normalize forgotten on the interpolated normal"},
                      BrokenCase{"ambient_lost", "the ambient term lost"}),
    [](const ::testing::TestParamInfo<BrokenCase>& param) {
      return std::string(param.param.name);
    });

TEST(Check, ReportHasATableAndImagesPerProgram) {
  const std::string dir = make_temp_dir() + "/report";
  const CliRun run = run_cli(
      {"check", "tests/check_cases/ambient_lost", "--backend", "llvmpipe", "--report", dir});
  EXPECT_EQ(run.exit_code, 1);
  const std::string index = read_file(dir + "/index.md");
  EXPECT_NE(index.find("| [ambient_lost]"), std::string::npos);
  EXPECT_NE(index.find("fail-tolerance"), std::string::npos);
  for (const char* suffix : {"backend", "reference", "error"}) {
    const auto png = read_file(dir + "/ambient_lost.llvmpipe." + suffix + ".png");
    ASSERT_GT(png.size(), 8u) << suffix;
    EXPECT_EQ(png.substr(1, 3), "PNG");
  }
}

}  // namespace
}  // namespace shadecheck::test

namespace shadecheck::test {
namespace {

TEST(Check, JUnitHasOneTestCasePerProgramAndBackend) {
  const std::string xml = make_temp_dir() + "/check.xml";
  const CliRun run =
      run_cli({"check", "tests/check_cases/light_flipped", "--backend", "all", "--junit", xml});
  EXPECT_EQ(run.exit_code, 1);
  const std::string text = read_file(xml);
  EXPECT_NE(text.find("tests=\"2\" failures=\"2\""), std::string::npos) << text;
  EXPECT_NE(text.find("<testcase classname=\"light_flipped\" name=\"llvmpipe\""), std::string::npos)
      << text;
  EXPECT_NE(text.find("<testcase classname=\"light_flipped\" name=\"softpipe\""), std::string::npos)
      << text;
  EXPECT_NE(text.find("<failure type=\"fail-tolerance\""), std::string::npos) << text;
}

}  // namespace
}  // namespace shadecheck::test

namespace shadecheck::test {
namespace {

// The JSON's results without their timings: what --quiet-timing must leave as it was.
nlohmann::json figures_of(nlohmann::json results) {
  for (auto& r : results) r.erase("timing_ms");
  return results;
}

TEST(Check, QuietTimingTimesEveryRunAloneAndKeepsItsFigures) {
  const std::string programs = make_temp_dir();
  for (const char* ext : {".scene.toml", ".vert", ".frag"})
    fs::copy_file(fs::path(SHADECHECK_SOURCE_DIR) / "shaders" / (std::string("LightedCube") + ext),
                  fs::path(programs) / (std::string("LightedCube") + ext));
  const auto contended = run_check_json({programs, "--backend", "all"}, 0);
  const std::string report = make_temp_dir() + "/report";
  const auto alone =
      run_check_json({programs, "--backend", "all", "--quiet-timing", "--report", report}, 0);
  ASSERT_EQ(alone["results"].size(), 2u);
  EXPECT_EQ(figures_of(alone["results"]), figures_of(contended["results"]));
  for (const auto& r : contended["results"])
    EXPECT_FALSE(r["timing_ms"]["measured_alone"].get<bool>());
  for (const auto& r : alone["results"]) {
    EXPECT_TRUE(r["timing_ms"]["measured_alone"].get<bool>()) << r["backend"];
    EXPECT_GT(r["timing_ms"]["backend_frame"].get<double>(), 0.0);
    EXPECT_GT(r["timing_ms"]["reference_and_comparison"].get<double>(), 0.0);
  }
  EXPECT_EQ(contended["summary"]["timing_seconds"].get<double>(), 0.0);
  const double timing = alone["summary"]["timing_seconds"].get<double>();
  EXPECT_GT(timing, 0.0);
  EXPECT_LT(timing, alone["summary"]["wall_seconds"].get<double>());
  const std::string index = read_file(report + "/index.md");
  EXPECT_NE(index.find("s of it timing each run alone"), std::string::npos) << index;
  EXPECT_NE(index.find("All are wall times taken alone (`--quiet-timing`)"), std::string::npos);
  EXPECT_NE(index.find("| (reference + compare) / frame |"), std::string::npos);
}

TEST(Check, QuietTimingSkipsARunThatHadNoFrame) {
  // A program that never finishes drawing has no times to take again; the others are still
  // timed alone, and the report says so.
  const std::string programs = make_temp_dir();
  for (const auto& [dir, name] :
       {std::pair{"shaders", "LightedCube"}, std::pair{"tests/check_cases/looping", "looping"}})
    for (const char* ext : {".scene.toml", ".vert", ".frag"})
      fs::copy_file(fs::path(SHADECHECK_SOURCE_DIR) / dir / (std::string(name) + ext),
                    fs::path(programs) / (std::string(name) + ext));
  const std::string report = make_temp_dir() + "/report";
  const auto j = run_check_json(
      {programs, "--backend", "llvmpipe", "--timeout", "1", "--quiet-timing", "--report", report},
      1);
  ASSERT_EQ(j["results"].size(), 2u);
  for (const auto& r : j["results"]) {
    const bool looping = r["program"] == "looping";
    EXPECT_EQ(r["timing_ms"]["measured_alone"].get<bool>(), !looping) << r["program"];
    if (looping) {
      EXPECT_EQ(r["verdict"], "timeout");
    }
  }
  EXPECT_NE(read_file(report + "/index.md").find("All are wall times taken alone"),
            std::string::npos);
}

TEST(Check, QuietTimingWithPortIsRefused) {
  const CliRun run = run_cli({"check", "shaders", "--quiet-timing", "--port", "glsl330"});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("--quiet-timing"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace shadecheck::test
