// `shadecheck merge`: shards' `check --json` files combined as if one check had run them all.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// A directory holding the chapter's program `name`: its scene and both shaders.
void copy_program(const std::string& name, const std::string& dir) {
  fs::create_directories(dir);
  for (const char* ext : {".scene.toml", ".vert", ".frag"}) {
    fs::copy_file(SHADECHECK_SOURCE_DIR "/shaders/" + name + ext, dir + "/" + name + ext);
  }
}

// What must not change between a sharded and an unsharded check (timings do).
json essentials(const json& results) {
  json out = json::array();
  for (const auto& r : results) {
    out.push_back({r["program"], r["backend"], r["verdict"], r["pixels_compared"],
                   r["pixels_out_of_tolerance"]});
  }
  return out;
}

class Merge : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = make_temp_dir();
    copy_program("LightedCube", dir_ + "/shard1");
    copy_program("PointLightedCube", dir_ + "/shard2");
    copy_program("LightedCube", dir_ + "/all");
    copy_program("PointLightedCube", dir_ + "/all");
    for (const char* name : {"shard1", "shard2", "all"}) {
      const auto run = run_cli({"check", name, "--json", std::string(name) + ".json"}, dir_);
      ASSERT_EQ(run.exit_code, 0) << run.err;
    }
  }
  static std::string dir_;
};
std::string Merge::dir_;

TEST_F(Merge, ShardsGiveWhatOneCheckGives) {
  const auto run = run_cli({"merge", "shard2.json", "shard1.json", "--json", "merged.json"}, dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "merged 2 files into merged.json: 4 runs: 4 passed, 0 failed\n");
  const json merged = json::parse(read_file(dir_ + "/merged.json"));
  const json all = json::parse(read_file(dir_ + "/all.json"));
  EXPECT_EQ(essentials(merged["results"]), essentials(all["results"]));
  for (const char* key : {"runs", "passed", "failed", "suspicious", "input_errors"})
    EXPECT_EQ(merged["summary"][key], all["summary"][key]) << key;
  const json s1 = json::parse(read_file(dir_ + "/shard1.json")),
             s2 = json::parse(read_file(dir_ + "/shard2.json"));
  EXPECT_DOUBLE_EQ(
      merged["summary"]["wall_seconds"].get<double>(),
      s1["summary"]["wall_seconds"].get<double>() + s2["summary"]["wall_seconds"].get<double>());
  EXPECT_EQ(merged["merged_from"], json::array({"shard2.json", "shard1.json"}));
}

TEST_F(Merge, FailuresGiveExitOne) {
  const auto fail = run_cli({"check", SHADECHECK_SOURCE_DIR "/tests/check_cases/clamp_dropped",
                             "--backend", "llvmpipe", "--json", "failing.json"},
                            dir_);
  ASSERT_EQ(fail.exit_code, 1) << fail.err;
  const auto run =
      run_cli({"merge", "shard1.json", "failing.json", "--json", "merged-fail.json"}, dir_);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  const json merged = json::parse(read_file(dir_ + "/merged-fail.json"));
  EXPECT_EQ(merged["summary"]["runs"], 3);
  EXPECT_EQ(merged["summary"]["failed"], 1);
}

TEST_F(Merge, RejectsFilesThatAreNotCheckResults) {
  write_file(dir_ + "/lint.json",
             run_cli({"lint", "--format", "json", "tests/lint_cases/unused.bad.vert"}).out);
  write_file(dir_ + "/garbage.json", "{ not json");
  write_file(dir_ + "/bad-result.json",
             R"({"results": [{"program": "P"}], "summary": {}, "diagnostics": []})");
  const auto run = run_cli({"merge", "shard1.json", "lint.json", "garbage.json", "bad-result.json",
                            "missing.json", "--json", "never.json"},
                           dir_);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "lint.json: error: not a `shadecheck check --json` result file: no \"results\" array "
            "[input]\n"
            "garbage.json: error: not JSON: expected the file `shadecheck check --json FILE` "
            "writes [input]\n"
            "bad-result.json: error: not a `shadecheck check --json` result file: results[0] has "
            "no \"backend\" string [input]\n"
            "missing.json: error: no such file [input]\n");
  EXPECT_FALSE(fs::exists(dir_ + "/never.json"));
}

TEST_F(Merge, RejectsTheSameRunTwice) {
  fs::copy_file(dir_ + "/shard1.json", dir_ + "/shard1-again.json",
                fs::copy_options::overwrite_existing);
  const auto run = run_cli(
      {"merge", "shard1.json", "shard2.json", "shard1-again.json", "--json", "never.json"}, dir_);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(
      run.err.find("shard1-again.json: error: LightedCube on llvmpipe is also in shard1.json"),
      std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(dir_ + "/never.json"));
}

TEST_F(Merge, NeedsAnOutputAndAWritableOne) {
  EXPECT_EQ(run_cli({"merge", "shard1.json"}, dir_).exit_code, 2);
  const auto run = run_cli({"merge", "shard1.json", "--json", "no/such/dir/out.json"}, dir_);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("[output]"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace shadecheck::test
