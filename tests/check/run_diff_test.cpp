// The diff of two check results: each kind of change is found, regressions come first, and a
// figure moves only beyond the threshold.
#include "check/run_diff.h"

#include <gtest/gtest.h>

namespace shadecheck::check {
namespace {

using nlohmann::json;

json run(const std::string& program, const std::string& backend, const std::string& verdict,
         double error = 1e-4) {
  return {{"program", program},
          {"backend", backend},
          {"verdict", verdict},
          {"max_abs_error", error},
          {"max_bound_rgba", {1e-3, 1e-3, 1e-3, 0.0}},
          {"reason", verdict == "pass" ? "" : "why it failed"}};
}

json result(std::vector<json> runs) {
  return {{"results", runs}, {"summary", json::object()}, {"diagnostics", json::array()}};
}

TEST(RunDiff, FindsEachKindOfChangeRegressionsFirst) {
  const json before = result({run("A", "llvmpipe", "pass"), run("B", "llvmpipe", "fail-tolerance"),
                              run("C", "llvmpipe", "fail-coverage"), run("D", "llvmpipe", "pass"),
                              run("E", "llvmpipe", "pass")});
  const json after = result({run("E", "llvmpipe", "pass"), run("D", "llvmpipe", "fail-vertex"),
                             run("C", "llvmpipe", "fail-tolerance"), run("B", "llvmpipe", "pass"),
                             run("F", "softpipe", "pass"), run("G", "softpipe", "unbounded")});
  const RunDiff diff = diff_results(before, after, {});
  ASSERT_EQ(diff.deltas.size(), 6u);
  EXPECT_EQ(diff.deltas[0].change, RunChange::Regression);
  EXPECT_EQ(diff.deltas[0].program, "D");
  EXPECT_EQ(diff.deltas[0].reason, "why it failed");
  EXPECT_EQ(diff.deltas[1].change, RunChange::Regression);  // a new run that fails
  EXPECT_EQ(diff.deltas[1].program, "G");
  EXPECT_EQ(diff.deltas[2].change, RunChange::Fixed);
  EXPECT_EQ(diff.deltas[3].change, RunChange::Changed);
  EXPECT_EQ(diff.deltas[4].change, RunChange::Added);
  EXPECT_EQ(diff.deltas[5].change, RunChange::Removed);
  EXPECT_EQ(diff.deltas[5].program, "A");
  EXPECT_EQ(diff.unchanged, 1);
  EXPECT_TRUE(diff.has_regression());
  EXPECT_EQ(diff_json(diff)["regression"], true);
}

TEST(RunDiff, AFigureMovesOnlyBeyondTheThreshold) {
  const json before = result({run("A", "llvmpipe", "pass", 1e-4)});
  EXPECT_TRUE(
      diff_results(before, result({run("A", "llvmpipe", "pass", 1.4e-4)}), {}).deltas.empty());
  const RunDiff moved = diff_results(before, result({run("A", "llvmpipe", "pass", 1.6e-4)}), {});
  ASSERT_EQ(moved.deltas.size(), 1u);
  EXPECT_EQ(moved.deltas[0].change, RunChange::Moved);
  EXPECT_EQ(moved.deltas[0].figure, "max_abs_error");
  EXPECT_FALSE(moved.has_regression());
  // Errors at rounding level are not compared at all.
  EXPECT_TRUE(diff_results(result({run("A", "llvmpipe", "pass", 1e-12)}),
                           result({run("A", "llvmpipe", "pass", 1e-10)}), {})
                  .deltas.empty());
  EXPECT_EQ(
      diff_results(before, result({run("A", "llvmpipe", "pass", 1.2e-4)}), {0.1}).deltas.size(),
      1u);
}

TEST(RunDiff, EveryFormatNamesTheRegression) {
  const RunDiff diff = diff_results(result({run("A", "llvmpipe", "pass")}),
                                    result({run("A", "llvmpipe", "fail-tolerance")}), {});
  EXPECT_NE(diff_text(diff).find("regression pass -> fail-tolerance"), std::string::npos)
      << diff_text(diff);
  EXPECT_NE(diff_markdown(diff).find("| A | llvmpipe | regression |"), std::string::npos);
  EXPECT_NE(diff_html(diff).find("<tr class=\"regression\"><td>A</td>"), std::string::npos);
  EXPECT_NE(diff_text(diff).find("1 regression,"), std::string::npos);
}

TEST(RunDiff, HtmlEscapesNames) {
  const RunDiff diff = diff_results(result({}), result({run("<b>&", "llvmpipe", "pass")}), {});
  EXPECT_NE(diff_html(diff).find("&lt;b&gt;&amp;"), std::string::npos);
  EXPECT_EQ(diff_html(diff).find("<b>&"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck::check
