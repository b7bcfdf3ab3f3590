// The GLSL mutator is only worth its place in the fuzzers if its mutants stay shaders: most must
// get through glslang's parser to the type checker and the rules, and between them they must set
// off many different rules. These tests hold it to that on the chapter's shaders.
#include "fuzz/glsl_mutator.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "validator/linter.h"

namespace shadecheck::fuzz {
namespace {

std::vector<validator::SourceFile> chapter_shaders() {
  std::vector<validator::SourceFile> files;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders")) {
    const auto stage = validator::stage_from_path(entry.path());
    if (!stage) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    files.push_back({entry.path().filename().string(),
                     std::string(std::istreambuf_iterator<char>(in), {}), *stage});
  }
  return files;
}

bool parses(const validator::LintResult& result) {
  for (const Diagnostic& d : result.diagnostics.items())
    if (d.message.find("syntax error") != std::string::npos) return false;
  return true;
}

TEST(GlslMutator, SameSeedSameMutant) {
  const std::string source = "void main() { gl_FragColor = vec4(1.0); }\n";
  for (std::uint32_t seed = 0; seed < 50; ++seed)
    EXPECT_EQ(mutate_glsl(source, seed, 4096), mutate_glsl(source, seed, 4096)) << seed;
}

TEST(GlslMutator, MutantsFitTheSize) {
  const std::string source = "void main() { gl_FragColor = vec4(1.0); }\n";
  for (std::uint32_t seed = 0; seed < 200; ++seed)
    EXPECT_LE(mutate_glsl(source, seed, 48).size(), 48u) << seed;
}

TEST(GlslMutator, MostMutantsParseAndTheyReachManyRules) {
  const auto shaders = chapter_shaders();
  ASSERT_GE(shaders.size(), 18u);
  int mutants = 0, changed = 0, parsed = 0;
  std::set<std::string> rules;
  for (const auto& shader : shaders) {
    for (std::uint32_t seed = 1; seed <= 25; ++seed) {
      validator::SourceFile mutant = shader;
      // libFuzzer stacks a few mutations on one input before it runs it; three here.
      for (std::uint32_t step = 0; step < 3; ++step)
        mutant.text = mutate_glsl(mutant.text, seed * 7919u + step, 1 << 16);
      ++mutants;
      changed += mutant.text != shader.text;
      const validator::LintResult result = validator::lint_shader(mutant, {});
      parsed += parses(result);
      for (const Diagnostic& d : result.diagnostics.items()) rules.insert(d.rule);
    }
  }
  EXPECT_GE(changed, mutants * 95 / 100);
  // Measured: 60% of these mutants parse (270 of 450), and they set off 11 different rules.
  EXPECT_GE(parsed, mutants * 50 / 100) << parsed << " of " << mutants;
  std::string seen;
  for (const auto& r : rules) seen += r + " ";
  EXPECT_GE(rules.size(), 9u) << seen;
}

}  // namespace
}  // namespace shadecheck::fuzz
