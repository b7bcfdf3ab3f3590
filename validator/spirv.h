// SPIR-V from GLSL ES 1.00: lift, glslang, spirv-val, spirv-opt, spirv-val again.
// Each stage reports under its own rule id, so a failure says which stage refused the module.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "report/diagnostic.h"
#include "validator/source.h"

namespace shadecheck::validator {

enum class Optimization { None, Performance, Size };  // -O0, -O, -Os

struct SpirvOptions {
  Optimization optimization = Optimization::Performance;
};

struct SpirvModule {
  std::vector<std::uint32_t> words;
  std::string lifted_source;  // the ES 3.10 text glslang compiled
};

// Every failure is a diagnostic: rule "spirv-glslang" (the lifted source did not compile),
// "spirv-val" (validation before or after optimisation), "spirv-opt", "spirv-names",
// "spirv-precision".
std::optional<SpirvModule> compile_to_spirv(const SourceFile& source, const SpirvOptions& options,
                                            Diagnostics& diags);

// What a SPIR-V module says about names and precision, read straight from its words.
struct SpirvFacts {
  std::map<std::uint32_t, std::string> names;        // OpName
  std::set<std::uint32_t> relaxed_precision;         // OpDecorate ... RelaxedPrecision
  std::map<std::uint32_t, std::uint32_t> variables;  // OpVariable id -> storage class
};
SpirvFacts inspect_spirv(const std::vector<std::uint32_t>& words);

std::string disassemble(const std::vector<std::uint32_t>& words);

}  // namespace shadecheck::validator
