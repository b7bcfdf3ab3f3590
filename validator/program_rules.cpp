#include <fmt/format.h>

#include "validator/rules.h"

namespace shadecheck::validator {

void check_program_rules(const AstFacts& vertex, const AstFacts& fragment, Diagnostics& diags) {
  const auto& vs = vertex.interface;
  const auto& fs = fragment.interface;
  for (const auto& in : fs.variables) {
    if (in.storage == Storage::Varying && in.statically_used) {
      const auto* out = vs.find(Storage::Varying, in.name);
      if (out == nullptr) {
        diags.error(
            fs.path, in.line, in.column, "link-varying-missing",
            fmt::format("varying '{}' is read here but the vertex shader {} does not declare it",
                        in.name, vs.path));
      } else if (out->type != in.type) {
        diags.error(fs.path, in.line, in.column, "link-varying-type",
                    fmt::format("varying '{}' is {} here but {} in {}", in.name, in.type, out->type,
                                vs.path));
      } else if (!out->statically_written) {
        diags.error(
            fs.path, in.line, in.column, "link-varying-unwritten",
            fmt::format("varying '{}' is read here but {} never writes it", in.name, vs.path));
      }
    }
    if (in.storage == Storage::Uniform) {
      const auto* other = vs.find(Storage::Uniform, in.name);
      if (other == nullptr) continue;
      if (other->type != in.type || other->precision != in.precision) {
        diags.error(
            fs.path, in.line, in.column, "link-uniform-mismatch",
            fmt::format("uniform '{}' is {} {} here but {} {} in {}; GLSL ES 1.00 section 4.3.4 "
                        "requires the same type and precision in both stages",
                        in.name, in.precision, in.type, other->precision, other->type, vs.path));
      }
    }
  }
  for (const auto& out : vs.variables) {
    if (out.storage != Storage::Varying || !out.statically_written) continue;
    const auto* in = fs.find(Storage::Varying, out.name);
    if (in == nullptr || !in->statically_used) {
      diags.warning(
          vs.path, out.line, out.column, "unused-varying",
          fmt::format("varying '{}' is written but {} never reads it", out.name, fs.path));
    }
  }
}

}  // namespace shadecheck::validator
