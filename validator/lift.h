// Lifting GLSL ES 1.00 or 3.00 to GLSL ES 3.10, the oldest dialect glslang turns into SPIR-V
// (glslang refuses SPIR-V from #version 100 and 300 es). Lines keep their numbers, so
// diagnostics from the lifted text point at the original.
#pragma once

#include <map>
#include <string>

#include "validator/source.h"

namespace shadecheck::validator {

struct LiftedSource {
  std::string text;
  // Identifiers renamed because they are keywords or built-ins in ES 3.10: new name -> original.
  std::map<std::string, std::string> renamed;
};

LiftedSource lift_to_es310(const SourceFile& source);

// The name of the fragment output that stands for gl_FragColor in the lifted source.
inline constexpr std::string_view kLiftedFragColor = "shadecheck_FragColor";
inline constexpr std::string_view kLiftedFragData = "shadecheck_FragData";

}  // namespace shadecheck::validator
