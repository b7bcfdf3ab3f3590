// Fidelity beside conformance, end to end: the chapter's per-fragment sphere with normalize
// dropped from its fragment shader, on 21 divisions, conforms to mediump on a backend that
// computes in fp32, and the check flags it (and fails it with --strict); the chapter's own
// programs are not flagged on either backend.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "program_copy.h"
#include "run_cli.h"

namespace shadecheck::test {
namespace {

const std::string kSphere = "PointLightedSphere_perFragment";

std::string dropped_normalize() {
  return copy_program(kSphere, {{".frag", "normalize(v_Normal)", "v_Normal"},
                                {".scene.toml", "divisions = 13", "divisions = 21"}});
}

// `check ARGS --json FILE` with llvmpipe's F16C taken away, so that it computes mediump in fp32.
CheckRun check_llvmpipe_fp32(const std::vector<std::string>& args, int expected_exit) {
  const std::string json = make_temp_dir() + "/results.json";
  std::vector<std::string> all = {"env", "GALLIUM_OVERRIDE_CPU_CAPS=sse4.1", SHADECHECK_CLI,
                                  "check"};
  all.insert(all.end(), args.begin(), args.end());
  all.insert(all.end(), {"--backend", "llvmpipe", "--json", json});
  const CliRun run = run_command(all);
  EXPECT_EQ(run.exit_code, expected_exit) << run.out << run.err;
  return {nlohmann::json::parse(read_file(json), nullptr, false), run.out, run.err};
}

void expect_flagged(const nlohmann::json& r) {
  EXPECT_EQ(r["verdict"], "pass") << r["reason"];
  EXPECT_EQ(r["precision"]["fragment_model"], "fp32");
  ASSERT_TRUE(r["suspicious"].is_object()) << r.dump(2);
  const auto& s = r["suspicious"];
  EXPECT_EQ(s["measured_precision"], "fp32");
  EXPECT_EQ(s["declared_precision"], "mediump");
  EXPECT_GT(s["bound_factor"].get<double>(), 20.0);  // 29 measured
  EXPECT_GT(s["pixels_beyond_bound"].get<int>(), 1000);
  EXPECT_NE(s["diagnosis"].get<std::string>().find("normalize forgotten"), std::string::npos) << s;
  EXPECT_TRUE(r["fidelity"]["own_pass"].get<bool>());
  EXPECT_TRUE(r["fidelity"]["suspicious"].get<bool>());
}

TEST(CheckFidelity, ADroppedNormalizeIsSuspiciousOnSoftpipe) {
  const std::string dir = dropped_normalize();
  const std::string out = make_temp_dir();
  const CheckRun run = check_with_json(
      {dir, "--backend", "softpipe", "--report", out + "/report", "--junit", out + "/junit.xml"},
      0);
  const auto r = result_for(run.json, kSphere, "softpipe");
  if (r.is_null()) return;
  expect_flagged(r);
  EXPECT_EQ(run.json["summary"]["passed"], 1);
  EXPECT_EQ(run.json["summary"]["suspicious"], 1);
  EXPECT_TRUE(text_has_verdict(run.out, kSphere, "softpipe", "pass")) << run.out;
  EXPECT_NE(run.out.find("    suspicious: The image conforms to the declared mediump precision but "
                         "is far outside fp32"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("1 passed (1 suspicious), 0 failed"), std::string::npos) << run.out;
  const std::string index = read_file(out + "/report/index.md");
  EXPECT_NE(index.find("**pass**, suspicious"), std::string::npos);
  EXPECT_NE(index.find("**Suspicious.** The image conforms"), std::string::npos);
  const std::string junit = read_file(out + "/junit.xml");
  EXPECT_NE(junit.find("<property name=\"suspicious\" value=\"true\"/>"), std::string::npos)
      << junit;
  EXPECT_EQ(junit.find("<failure"), std::string::npos) << junit;
}

TEST(CheckFidelity, StrictMakesTheDroppedNormalizeAFailure) {
  const CheckRun run =
      check_with_json({dropped_normalize(), "--backend", "softpipe", "--strict"}, 1);
  const auto r = result_for(run.json, kSphere, "softpipe");
  if (r.is_null()) return;
  EXPECT_EQ(r["verdict"], "fail-fidelity") << r["reason"];
  EXPECT_NE(r["reason"].get<std::string>().find("far outside fp32"), std::string::npos)
      << r["reason"];
  EXPECT_TRUE(r["suspicious"].is_object());
  EXPECT_EQ(run.json["summary"]["failed"], 1);
  EXPECT_TRUE(text_has_verdict(run.out, kSphere, "softpipe", "fail-fidelity")) << run.out;
}

TEST(CheckFidelity, ADroppedNormalizeIsSuspiciousOnLlvmpipeInFp32) {
  const CheckRun run = check_llvmpipe_fp32({dropped_normalize()}, 0);
  const auto r = result_for(run.json, kSphere, "llvmpipe");
  if (r.is_null()) return;
  if (r["run"]["fragment_precision"]["measured_mantissa_bits"]["mediump"] != 23)
    GTEST_SKIP() << "GALLIUM_OVERRIDE_CPU_CAPS did not take llvmpipe to fp32 here";
  expect_flagged(r);
  const CheckRun strict = check_llvmpipe_fp32({dropped_normalize(), "--strict"}, 1);
  EXPECT_EQ(result_for(strict.json, kSphere, "llvmpipe")["verdict"], "fail-fidelity");
}

void expect_none_flagged(const nlohmann::json& j, std::size_t runs) {
  ASSERT_EQ(j["results"].size(), runs);
  EXPECT_EQ(j["summary"]["suspicious"], 0);
  for (const auto& r : j["results"]) {
    EXPECT_EQ(r["verdict"], "pass")
        << r["program"] << " on " << r["backend"] << ": " << r["reason"];
    EXPECT_TRUE(r["suspicious"].is_null())
        << r["program"] << " on " << r["backend"] << ": " << r["suspicious"];
    ASSERT_TRUE(r["fidelity"].is_object()) << r["program"];
    EXPECT_EQ(r["fidelity"]["pixels_beyond_bound"], 0) << r["program"] << " on " << r["backend"];
  }
}

TEST(CheckFidelity, TheChaptersProgramsAreNotFlaggedOnEitherBackend) {
  const std::size_t programs = chapter_programs().size();
  expect_none_flagged(check_with_json({"shaders", "--backend", "all", "--strict"}, 0).json,
                      2 * programs);
  expect_none_flagged(check_llvmpipe_fp32({"shaders", "--strict"}, 0).json, programs);
}

TEST(CheckFidelity, TheHelpNamesStrict) {
  const CliRun run = run_cli({"check", "--help"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("--strict"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("fail-fidelity"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace shadecheck::test
