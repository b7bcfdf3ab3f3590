#include "validator/reflect.h"

#include "validator/linter.h"

namespace shadecheck::validator {

std::optional<ShaderInterface> reflect_shader(const SourceFile& source, Diagnostics& diags) {
  LintOptions options;
  options.target = Target::GLES2;  // reflection needs a parse, not the WebGL verdict
  LintResult result = lint_shader(source, options);
  for (const auto& d : result.diagnostics.items()) {
    if (d.severity == Severity::Error) diags.add(d);
  }
  if (!result.facts) return std::nullopt;
  return result.facts->interface;
}

std::optional<ProgramInterface> reflect_program(const SourceFile& vertex,
                                                const SourceFile& fragment, Diagnostics& diags) {
  auto vs = reflect_shader(vertex, diags);
  auto fs = reflect_shader(fragment, diags);
  if (!vs || !fs) return std::nullopt;
  return combine(*vs, *fs);
}

}  // namespace shadecheck::validator
