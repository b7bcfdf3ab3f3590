// `shadecheck --version`: each library, what it was built against and, where knowable, runs with.
#include <gtest/gtest.h>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

std::string line_of(const std::string& text, const std::string& library) {
  const auto at = text.find("  " + library + " ");
  if (at == std::string::npos) return "";
  return text.substr(at, text.find('\n', at) - at);
}

TEST(Version, EveryLibraryBuiltAgainstAndRunsWith) {
  const auto run = run_cli({"--version"});
  ASSERT_EQ(run.exit_code, 0);
  EXPECT_TRUE(run.out.starts_with("shadecheck 0."));
  for (const char* lib : {"glslang", "SPIRV-Tools", "SPIRV-Cross", "Mesa", "GLM"}) {
    const std::string line = line_of(run.out, lib);
    EXPECT_NE(line.find("built against "), std::string::npos) << lib << ": " << line;
    EXPECT_NE(line.find("runs with"), std::string::npos) << lib << ": " << line;
  }
  EXPECT_NE(line_of(run.out, "glslang").find("runs with 12."), std::string::npos);
  EXPECT_NE(line_of(run.out, "SPIRV-Cross").find("runs with the same (static"), std::string::npos);
  // The running Mesa, asked of a context in a child process: "runs with 22.3.6 (GL_VERSION ...".
  const std::string mesa = line_of(run.out, "Mesa");
  EXPECT_NE(mesa.find("runs with 2"), std::string::npos) << mesa;
  EXPECT_NE(mesa.find("(GL_VERSION \""), std::string::npos) << mesa;
  EXPECT_NE(mesa.find("GL_RENDERER \"llvmpipe"), std::string::npos) << mesa;
}

}  // namespace
}  // namespace shadecheck::test
