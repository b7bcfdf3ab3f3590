// The progress line: shown on a terminal outside CI, never in a log.
#include <sstream>

#include <gtest/gtest.h>

#include "cli/progress.h"

namespace shadecheck::cli {
namespace {

TEST(Progress, OnlyOnATerminalOutsideCi) {
  EXPECT_TRUE(wants_progress(true, nullptr));
  EXPECT_TRUE(wants_progress(true, ""));
  EXPECT_TRUE(wants_progress(true, "false"));
  EXPECT_TRUE(wants_progress(true, "0"));
  EXPECT_FALSE(wants_progress(true, "true"));
  EXPECT_FALSE(wants_progress(true, "1"));  // some systems say 1
  EXPECT_FALSE(wants_progress(false, nullptr));
  EXPECT_FALSE(wants_progress(false, "true"));
}

TEST(Progress, RewritesOneLineAndWipesIt) {
  std::ostringstream out;
  {
    ProgressLine line(true, out);
    line.update(3, 120, "LightedCube on llvmpipe");
    EXPECT_EQ(out.str().rfind("\r\033[K[  3/120] ", 0), 0u) << out.str();
    EXPECT_NE(out.str().find(" s  LightedCube on llvmpipe"), std::string::npos);
    line.finish();
    EXPECT_TRUE(out.str().ends_with("\r\033[K"));
    const auto size = out.str().size();
    line.finish();  // once only
    EXPECT_EQ(out.str().size(), size);
  }
}

TEST(Progress, DisabledWritesNothing) {
  std::ostringstream out;
  {
    ProgressLine line(false, out);
    line.update(1, 2, "x");
  }
  EXPECT_EQ(out.str(), "");
}

}  // namespace
}  // namespace shadecheck::cli
