// The chapter's programs: every shader lints clean and compiles to valid SPIR-V that keeps its
// interface names and precision; the errata listing is rejected with the right diagnostic.
#include <cstring>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <spirv-tools/libspirv.hpp>

#include "run_cli.h"
#include "validator/spirv.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> chapter_shaders() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(SHADECHECK_SOURCE_DIR) / "shaders")) {
    const auto ext = e.path().extension();
    if (ext == ".vert" || ext == ".frag")
      files.push_back("shaders/" + e.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Chapter, HasAllNinePrograms) { EXPECT_EQ(chapter_shaders().size(), 18u); }

TEST(Chapter, EveryProgramLintsCleanAsAProgram) {
  std::vector<std::string> args = {"lint", "--link", "-Werror"};
  for (const auto& f : chapter_shaders()) args.push_back(f);
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "18 files checked: 0 errors, 0 warnings\n");
}

// The names of the attributes, uniforms and varyings `source` declares, one per line as the
// chapter writes them (`uniform mat4 u_MvpMatrix;`, with an optional precision qualifier).
std::set<std::string> declared_interface(const std::string& source) {
  static const std::regex declaration(
      R"(^\s*(attribute|uniform|varying)\s+(\w+\s+)?\w+\s+(\w+)\s*;)");
  std::set<std::string> names;
  std::istringstream lines(source);
  std::string line;
  std::smatch m;
  while (std::getline(lines, line))
    if (std::regex_search(line, m, declaration)) names.insert(m[3].str());
  return names;
}

TEST(Chapter, DeclaredInterfaceReadsTheChaptersDeclarations) {
  EXPECT_EQ(
      declared_interface(
          "attribute vec4 a_Position;\nuniform mediump vec3 u_Light; // c\nvarying vec4 v_Color;\n"
          "vec3 a_not;\n"),
      (std::set<std::string>{"a_Position", "u_Light", "v_Color"}));
}

class ChapterShader : public ::testing::TestWithParam<std::string> {};

TEST_P(ChapterShader, CompilesToValidSpirvAtEveryLevel) {
  const std::string dir = make_temp_dir();
  for (const char* level : {"-O", "-Os", "-O0"}) {
    const std::string out = dir + "/out.spv";
    const CliRun run = run_cli({"compile", GetParam(), "-o", out, level});
    ASSERT_EQ(run.exit_code, 0) << level << "\n" << run.err;
    const std::string bytes = read_file(out);
    ASSERT_EQ(bytes.size() % 4, 0u);
    std::vector<std::uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    spvtools::SpirvTools tools(SPV_ENV_OPENGL_4_5);
    EXPECT_TRUE(tools.Validate(words)) << level;
    const auto facts = validator::inspect_spirv(words);
    // The SPIR-V keeps exactly the interface names the source declares (a_, u_, v_), at every
    // level: reflection and the check's bindings look them up by name.
    std::set<std::string> kept;
    for (const auto& [id, name] : facts.names)
      if (name.starts_with("u_") || name.starts_with("a_") || name.starts_with("v_"))
        kept.insert(name);
    EXPECT_EQ(kept,
              declared_interface(read_file(std::string(SHADECHECK_SOURCE_DIR) + "/" + GetParam())))
        << level;
    if (GetParam().ends_with(".frag")) {
      // Fragment shaders declare mediump: RelaxedPrecision must survive spirv-opt.
      EXPECT_FALSE(facts.relaxed_precision.empty()) << level;
    }
  }
}

std::string shader_test_name(const ::testing::TestParamInfo<std::string>& param) {
  std::string n = fs::path(param.param).filename().string();
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(AllShaders, ChapterShader, ::testing::ValuesIn(chapter_shaders()),
                         shader_test_name);

TEST(Chapter, ErrataListingIsRejected) {
  const CliRun run = run_cli({"lint", "shaders/errata/LightedCube_ambient.vert"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("'lightDirection': undeclared identifier [glsl-compile]"),
            std::string::npos)
      << run.err;
}

TEST(Chapter, FixedAmbientProgramUsesTheDeclaredUniform) {
  const CliRun run = run_cli({"reflect", "--format", "json", "shaders/LightedCube_ambient.vert"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("\"u_LightDirection\""), std::string::npos);
}

}  // namespace
}  // namespace shadecheck::test
