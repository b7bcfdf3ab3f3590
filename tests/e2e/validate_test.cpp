// `shadecheck validate DIR` as a CI job runs it: a line per program, a summary, and the exit code
// that fails the job when any program does.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

// LightedCube as the chapter has it, and Broken: the same pair with its fragment shader reading
// an undeclared varying.
std::string folder_with_a_broken_program() {
  const std::string dir = make_temp_dir();
  const std::string shaders = std::string(SHADECHECK_SOURCE_DIR) + "/shaders/";
  for (const char* ext : {".vert", ".frag"})
    fs::copy_file(shaders + "LightedCube" + ext, dir + "/LightedCube" + ext);
  fs::copy_file(shaders + "LightedCube.vert", dir + "/Broken.vert");
  std::string frag = read_file(shaders + "LightedCube.frag");
  const auto at = frag.find("gl_FragColor = v_Color;");
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) frag.replace(at, 23, "gl_FragColor = v_Colour;");
  write_file(dir + "/Broken.frag", frag);
  return dir;
}

TEST(Validate, AFailingProgramFailsTheFolderWithExit1AndSaysWhich) {
  const CliRun run = run_cli({"validate", folder_with_a_broken_program()});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.out.find("Broken                             FAIL  (2 errors, 0 warnings)"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("LightedCube                        ok    (0 errors, 0 warnings)"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.err.find("Broken.frag:7:"), std::string::npos)
      << run.err;  // the diagnostic, at its line
  EXPECT_NE(run.err.find("v_Colour"), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("2 programs: 1 passed lint and SPIR-V validation, 1 failed"),
            std::string::npos)
      << run.out;
}

TEST(Validate, TheChaptersFolderPassesWithExit0) {
  const CliRun run = run_cli({"validate", "shaders"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("9 programs: 9 passed lint and SPIR-V validation, 0 failed"),
            std::string::npos)
      << run.out;
  EXPECT_EQ(run.out.find("FAIL"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace shadecheck::test
