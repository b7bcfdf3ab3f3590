// check --retries: a failing run drawn again that passes is flaky, with every try's verdict in its
// reason; one that fails the same way every time keeps its verdict.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "check/conformance.h"
#include "check/port_run.h"
#include "check/retries.h"

namespace shadecheck::check {
namespace {

const std::string kSource = SHADECHECK_SOURCE_DIR;

CheckOptions llvmpipe() {
  CheckOptions options;
  options.backends = {runner::BackendKind::Llvmpipe};
  options.images = false;
  return options;
}

TEST(Retries, ARunThatPassesWhenDrawnAgainIsFlaky) {
  const auto options = llvmpipe();
  CheckResult result = run_check(kSource + "/shaders", options);
  ASSERT_GE(result.runs.size(), 2u);
  for (const auto& run : result.runs)
    ASSERT_EQ(run.judgement.verdict, Verdict::Pass) << run.program;
  // As a driver that drew this frame wrong once would have it.
  result.runs[0].judgement = {Verdict::FailTolerance, "drawn wrong"};
  retry_failures(options, 2, result);
  EXPECT_EQ(result.runs[0].judgement.verdict, Verdict::Flaky);
  EXPECT_FALSE(is_failure(result.runs[0].judgement.verdict));
  EXPECT_NE(result.runs[0].judgement.reason.find("2 tries gave fail-tolerance, pass"),
            std::string::npos)
      << result.runs[0].judgement.reason;
  for (std::size_t i = 1; i < result.runs.size(); ++i)
    EXPECT_EQ(result.runs[i].judgement.verdict, Verdict::Pass) << result.runs[i].program;
}

TEST(Retries, ARunThatFailsTheSameWayEveryTimeKeepsItsVerdict) {
  const auto options = llvmpipe();
  CheckResult result = run_check(kSource + "/tests/check_cases/clamp_dropped", options);
  ASSERT_EQ(result.runs.size(), 1u);
  ASSERT_EQ(result.runs[0].judgement.verdict, Verdict::FailTolerance);
  retry_failures(options, 2, result);
  EXPECT_EQ(result.runs[0].judgement.verdict, Verdict::FailTolerance);
  EXPECT_TRUE(is_failure(result.runs[0].judgement.verdict));
  EXPECT_NE(result.runs[0].judgement.reason.find("The same in 2 more tries."), std::string::npos)
      << result.runs[0].judgement.reason;
}

// With --port the port is drawn again beside the original, as the first try drew them.
TEST(Retries, APortRunIsDrawnAgainAsAPort) {
  auto options = llvmpipe();
  options.port = validator::PortTarget::Glsl330;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("retries-port-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* ext : {".vert", ".frag", ".scene.toml"})
    std::filesystem::copy_file(kSource + "/shaders/PointLightedSphere_perFragment" + ext,
                               dir / (std::string("PointLightedSphere_perFragment") + ext),
                               std::filesystem::copy_options::overwrite_existing);
  CheckResult result = run_port_check(dir, options);
  ASSERT_EQ(result.runs.size(), 1u);
  ASSERT_EQ(result.runs[0].judgement.verdict, Verdict::Pass) << result.runs[0].judgement.reason;
  ASSERT_TRUE(result.runs[0].port);
  result.runs[0].judgement = {Verdict::FailVsOriginal, "drawn wrong"};
  retry_failures(options, 1, result);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(result.runs[0].judgement.verdict, Verdict::Flaky);
  EXPECT_NE(result.runs[0].judgement.reason.find("2 tries gave fail-vs-original, pass"),
            std::string::npos)
      << result.runs[0].judgement.reason;
}

}  // namespace
}  // namespace shadecheck::check
