// `check --shard K/N` and merging the shards: one result as if one check had run them all, and
// sets of shards that overlap, miss one or mix two cuts refused with a reason.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "program_set.h"
#include "run_cli.h"

namespace shadecheck::test {
namespace {

using nlohmann::json;

json essentials(const json& results) {
  json out = json::array();
  for (const auto& r : results)
    out.push_back({r["program"], r["scene"], r["backend"], r["verdict"], r["max_abs_error"]});
  return out;
}

// One test for everything that needs the four checks: each test is a process of its own, and
// the checks are most of its time.
TEST(Shards, MergedShardsAreTheUnshardedCheckAndBadSetsAreRefused) {
  const std::string dir = make_temp_dir();
  make_program_set(dir + "/programs", 4);
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--json", "all.json"},
                                               {"--shard", "1/3", "--json", "s1.json"},
                                               {"--shard", "2/3", "--json", "s2.json"},
                                               {"--shard", "3/3", "--json", "s3.json"}}) {
    std::vector<std::string> command = {"check", "programs", "--backend", "llvmpipe"};
    command.insert(command.end(), args.begin(), args.end());
    const auto run = run_cli(command, dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  const auto read = [&](const std::string& name) {
    return json::parse(read_file(dir + "/" + name));
  };

  // Each shard runs every third program from its own, and says which shard it is.
  const json s1 = read("s1.json"), s2 = read("s2.json"), s3 = read("s3.json");
  ASSERT_EQ(s1["results"].size(), 2u);  // programs 1 and 4 of 4
  EXPECT_EQ(s1["results"][0]["program"], "LightedCube");
  EXPECT_EQ(s1["results"][1]["program"], "PointLightedSphere_perFragment");
  EXPECT_EQ(s2["results"].size(), 1u);
  EXPECT_EQ(s3["results"].size(), 1u);
  EXPECT_EQ(s2["shard"]["index"], 2);
  EXPECT_EQ(s2["shard"]["count"], 3);
  EXPECT_EQ(s2["shard"]["programs_in_set"], 4);
  EXPECT_EQ(s2["shard"]["backends"], json::array({"llvmpipe"}));
  EXPECT_EQ(s1["shard"]["set_digest"], s3["shard"]["set_digest"]);
  EXPECT_FALSE(read("all.json").contains("shard"));

  // Merged in any order, they are the unsharded check.
  const auto merged_run =
      run_cli({"merge", "s3.json", "s1.json", "s2.json", "--json", "merged.json"}, dir);
  ASSERT_EQ(merged_run.exit_code, 0) << merged_run.err;
  const json merged = read("merged.json");
  EXPECT_EQ(essentials(merged["results"]), essentials(read("all.json")["results"]));
  EXPECT_EQ(merged["summary"]["runs"], 4);
  EXPECT_FALSE(merged.contains("shard"));

  const auto refused = [&](const std::vector<std::string>& files, const std::string& message) {
    std::vector<std::string> command = {"merge"};
    command.insert(command.end(), files.begin(), files.end());
    command.insert(command.end(), {"--json", "never.json"});
    const auto run = run_cli(command, dir);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/never.json"));
  };
  refused({"s1.json", "s3.json"}, "shard 2/3 (llvmpipe) is missing: given 1/3, 3/3");
  refused({"s1.json", "s2.json", "s3.json", "s2.json"},
          "shard 2/3 (llvmpipe) is given twice: here and in s2.json");
  // Another cut of the same programs: 2 of 2, made by editing a shard's mark as a stale file would
  // have it.
  json half = s2;
  half["shard"]["count"] = 2;
  write_file(dir + "/half2.json", half.dump());
  refused({"s1.json", "half2.json"}, "half2.json: error: is shard 2/2 but s1.json is shard 1/3");
  json other_set = s2;
  other_set["shard"]["set_digest"] = "0000000000000000";
  write_file(dir + "/other.json", other_set.dump());
  refused({"s1.json", "other.json", "s3.json"},
          "shard 2/3 was cut from a different set of programs than s1.json");
}

TEST(Shards, AnEmptyShardIsAnEmptyResultNotAnError) {
  const std::string dir = make_temp_dir();
  make_program_set(dir + "/programs", 2);
  const auto run = run_cli(
      {"check", "programs", "--backend", "llvmpipe", "--shard", "7/8", "--json", "empty.json"},
      dir);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const json empty = json::parse(read_file(dir + "/empty.json"));
  EXPECT_EQ(empty["results"].size(), 0u);
  EXPECT_EQ(empty["shard"]["index"], 7);
  EXPECT_EQ(empty["shard"]["programs_in_set"], 2);
}

TEST(Shards, BadShardsAreUsageErrors) {
  for (const char* bad : {"0/3", "4/3", "x/y", "3"}) {
    const auto run = run_cli({"check", "shaders", "--shard", bad});
    EXPECT_EQ(run.exit_code, 2) << bad;
    EXPECT_NE(run.err.find(std::string("--shard: ") + bad + ": "), std::string::npos) << run.err;
  }
}

}  // namespace
}  // namespace shadecheck::test
