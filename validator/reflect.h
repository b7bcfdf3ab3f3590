// `shadecheck reflect`: the active interface, which later stages bind by name.
#pragma once

#include <optional>

#include "report/diagnostic.h"
#include "validator/interface.h"
#include "validator/source.h"

namespace shadecheck::validator {

// The shader's interface as glslang sees it; nullopt (with its errors in diags) when it does not
// compile.
std::optional<ShaderInterface> reflect_shader(const SourceFile& source, Diagnostics& diags);

// Both stages, combined; nullopt when either does not compile.
std::optional<ProgramInterface> reflect_program(const SourceFile& vertex,
                                                const SourceFile& fragment, Diagnostics& diags);

}  // namespace shadecheck::validator
