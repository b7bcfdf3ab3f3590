#include "validator/spirv.h"

#include <cstring>

#include <fmt/format.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include "validator/glslang_frontend.h"
#include "validator/glslang_messages.h"
#include "validator/linter.h"
#include "validator/lift.h"
#include "validator/limits.h"

namespace shadecheck::validator {

namespace {

// OpenGL SPIR-V keeps loose uniforms and their names, which host code looks up by name.
constexpr spv_target_env kTargetEnv = SPV_ENV_OPENGL_4_5;

std::optional<std::vector<std::uint32_t>> run_glslang(const SourceFile& source,
                                                      const std::string& lifted,
                                                      Diagnostics& diags) {
  initialize_glslang();
  const EShLanguage language = source.stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(language);
  const char* strings[] = {lifted.c_str()};
  const int lengths[] = {static_cast<int>(lifted.size())};
  const char* names[] = {source.path.c_str()};
  shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientOpenGL, 100);
  shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  shader.setAutoMapLocations(true);
  shader.setAutoMapBindings(true);
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgCascadingErrors);
  const SourceFile lifted_file{source.path, lifted, source.stage};
  Diagnostics log;
  const bool parsed = shader.parse(GetDefaultResources(), 310, false, messages);
  adapt_glslang_log(shader.getInfoLog(), lifted_file, log);
  glslang::TProgram program;
  bool linked = false;
  if (parsed) {
    program.addShader(&shader);
    linked = program.link(messages) && program.mapIO();
    adapt_glslang_log(program.getInfoLog(), lifted_file, log);
  }
  for (auto& d : log.items()) {
    d.rule = "spirv-glslang";
    d.message = "lifted to ES 3.10: " + d.message;
    diags.add(d);
  }
  if (!linked) return std::nullopt;
  std::vector<std::uint32_t> words;
  glslang::SpvOptions spv_options;
  spv_options.disableOptimizer = true;  // spirv-opt runs as its own pass below
  glslang::GlslangToSpv(*program.getIntermediate(language), words, &spv_options);
  return words;
}

bool validate(const std::string& path, const std::vector<std::uint32_t>& words,
              std::string_view when, Diagnostics& diags) {
  spvtools::SpirvTools tools(kTargetEnv);
  bool ok = true;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& pos,
                               const char* message) {
    diags.error(path, 0, 0, "spirv-val", fmt::format("{}: word {}: {}", when, pos.index, message));
    ok = false;
  });
  return tools.Validate(words) && ok;
}

bool optimize(const std::string& path, Optimization level, std::vector<std::uint32_t>& words,
              Diagnostics& diags) {
  if (level == Optimization::None) return true;
  spvtools::Optimizer optimizer(kTargetEnv);
  optimizer.SetMessageConsumer(
      [&](spv_message_level_t lvl, const char*, const spv_position_t&, const char* message) {
        if (lvl <= SPV_MSG_ERROR) diags.error(path, 0, 0, "spirv-opt", message);
      });
  if (level == Optimization::Performance)
    optimizer.RegisterPerformancePasses();
  else
    optimizer.RegisterSizePasses();
  std::vector<std::uint32_t> optimized;
  if (!optimizer.Run(words.data(), words.size(), &optimized)) return false;
  words = std::move(optimized);
  return true;
}

// The interface must survive by name, and mediump/lowp must stay RelaxedPrecision.
void check_interface(const SourceFile& source, const std::vector<std::uint32_t>& words,
                     Diagnostics& diags) {
  LintOptions lint_options;
  lint_options.target = Target::GLES2;
  const LintResult lint = lint_shader(source, lint_options);
  if (!lint.facts) return;
  const SpirvFacts facts = inspect_spirv(words);
  for (const auto& v : lint.facts->interface.variables) {
    if (!v.statically_used) continue;  // spirv-opt may drop what is never used
    std::optional<std::uint32_t> id;
    for (const auto& [i, name] : facts.names) {
      if (name == v.name && facts.variables.count(i)) id = i;
    }
    if (!id) {
      diags.error(source.path, v.line, v.column, "spirv-names",
                  fmt::format("{} '{}' has no OpName in the SPIR-V", to_string(v.storage), v.name));
      continue;
    }
    const bool relaxed = v.precision == "mediump" || v.precision == "lowp";
    if (relaxed && !facts.relaxed_precision.count(*id)) {
      diags.error(source.path, v.line, v.column, "spirv-precision",
                  fmt::format("{} '{}' is {} but its SPIR-V variable lost RelaxedPrecision",
                              to_string(v.storage), v.name, v.precision));
    }
  }
}

std::vector<std::uint32_t> encode_string(const std::string& text) {
  std::vector<std::uint32_t> words((text.size() + 4) / 4, 0);  // NUL-terminated, padded
  std::memcpy(words.data(), text.data(), text.size());
  return words;
}

// The lift renamed identifiers that GLSL ES 3.10 reserves ("sample" -> "sample_"). OpName and
// OpMemberName are what host-side reflection reads, so they get the shader's own names back.
std::vector<std::uint32_t> restore_names(const std::vector<std::uint32_t>& words,
                                         const std::map<std::string, std::string>& renamed) {
  if (renamed.empty() || words.size() < 5) return words;
  constexpr std::uint32_t kOpName = 5, kOpMemberName = 6;
  std::vector<std::uint32_t> out(words.begin(), words.begin() + 5);
  std::size_t i = 5;
  while (i < words.size()) {
    const std::uint32_t count = words[i] >> 16;
    const std::uint32_t opcode = words[i] & 0xFFFF;
    if (count == 0 || i + count > words.size()) break;
    const std::size_t operands = opcode == kOpName ? 1 : opcode == kOpMemberName ? 2 : 0;
    if (operands > 0 && count > operands + 1) {
      const char* text = reinterpret_cast<const char*>(&words[i + 1 + operands]);
      const std::string name(text, strnlen(text, (count - 1 - operands) * 4));
      if (auto it = renamed.find(name); it != renamed.end()) {
        const auto encoded = encode_string(it->second);
        out.push_back(static_cast<std::uint32_t>((1 + operands + encoded.size()) << 16) | opcode);
        out.insert(out.end(), words.begin() + static_cast<std::ptrdiff_t>(i + 1),
                   words.begin() + static_cast<std::ptrdiff_t>(i + 1 + operands));
        out.insert(out.end(), encoded.begin(), encoded.end());
        i += count;
        continue;
      }
    }
    out.insert(out.end(), words.begin() + static_cast<std::ptrdiff_t>(i),
               words.begin() + static_cast<std::ptrdiff_t>(i + count));
    i += count;
  }
  return out;
}

}  // namespace

std::optional<SpirvModule> compile_to_spirv(const SourceFile& source, const SpirvOptions& options,
                                            Diagnostics& diags) {
  if (!check_input_limits(source, diags)) return std::nullopt;
  const LiftedSource lifted = lift_to_es310(source);
  auto words = run_glslang(source, lifted.text, diags);
  if (!words) return std::nullopt;
  if (!validate(source.path, *words, "after glslang", diags)) return std::nullopt;
  if (!optimize(source.path, options.optimization, *words, diags)) return std::nullopt;
  *words = restore_names(*words, lifted.renamed);
  if (!validate(source.path, *words, "after spirv-opt", diags)) return std::nullopt;
  check_interface(source, *words, diags);
  if (diags.has_errors()) return std::nullopt;
  return SpirvModule{std::move(*words), lifted.text};
}

SpirvFacts inspect_spirv(const std::vector<std::uint32_t>& words) {
  constexpr std::uint32_t kOpName = 5, kOpDecorate = 71, kOpVariable = 59, kRelaxedPrecision = 0;
  SpirvFacts facts;
  std::size_t i = 5;  // after the header
  while (i < words.size()) {
    const std::uint32_t count = words[i] >> 16;
    const std::uint32_t opcode = words[i] & 0xFFFF;
    if (count == 0 || i + count > words.size()) break;
    if (opcode == kOpName && count >= 3) {
      const char* text = reinterpret_cast<const char*>(&words[i + 2]);
      facts.names[words[i + 1]] = std::string(text, strnlen(text, (count - 2) * 4));
    } else if (opcode == kOpDecorate && count >= 3 && words[i + 2] == kRelaxedPrecision) {
      facts.relaxed_precision.insert(words[i + 1]);
    } else if (opcode == kOpVariable && count >= 4) {
      facts.variables[words[i + 2]] = words[i + 3];
    }
    i += count;
  }
  return facts;
}

std::string disassemble(const std::vector<std::uint32_t>& words) {
  spvtools::SpirvTools tools(kTargetEnv);
  std::string text;
  tools.Disassemble(words, &text,
                    SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT);
  return text;
}

}  // namespace shadecheck::validator
