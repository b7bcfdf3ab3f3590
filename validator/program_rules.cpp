#include <algorithm>

#include <fmt/format.h>

#include "validator/rules.h"

namespace shadecheck::validator {

namespace {

bool invariant_output(const AstFacts& vertex, const std::string& name) {
  return vertex.invariant_all || vertex.invariant.count(name) > 0;
}

// GLSL ES 1.00 section 4.6.4: the invariance of a varying must match in the two stages, and
// gl_FragCoord and gl_PointCoord may be invariant only where gl_Position and gl_PointSize are.
// The fragment shader's #pragma STDGL invariant(all) reaches only its outputs, not varyings.
void check_invariance(const AstFacts& vertex, const AstFacts& fragment, Diagnostics& diags) {
  const auto& vs = vertex.interface;
  const auto& fs = fragment.interface;
  for (const auto& in : fs.variables) {
    if (in.storage != Storage::Varying || !in.statically_used) continue;
    if (vs.find(Storage::Varying, in.name) == nullptr) continue;
    const bool out_invariant = invariant_output(vertex, in.name);
    const bool in_invariant = fragment.invariant.count(in.name) > 0;
    if (out_invariant == in_invariant) continue;
    diags.error(fs.path, in.line, in.column, "link-invariance-mismatch",
                fmt::format("varying '{}' is {} here but {} in {}; GLSL ES 1.00 section 4.6.4 "
                            "requires the same invariance in both stages",
                            in.name, in_invariant ? "invariant" : "not invariant",
                            out_invariant ? "invariant" : "not invariant", vs.path));
  }
  for (const auto& [input, output] :
       {std::pair<std::string, std::string>{"gl_FragCoord", "gl_Position"},
        {"gl_PointCoord", "gl_PointSize"}}) {
    const auto site = fragment.invariant.find(input);
    if (site == fragment.invariant.end() || invariant_output(vertex, output)) continue;
    diags.error(fs.path, site->second.line, site->second.column, "link-invariance-mismatch",
                fmt::format("'{}' is invariant here but '{}' is not in {}; GLSL ES 1.00 section "
                            "4.6.4 allows an invariant {} only with an invariant {}",
                            input, output, vs.path, input, output));
  }
}

}  // namespace

void check_program_rules(const AstFacts& vertex, const AstFacts& fragment, Diagnostics& diags) {
  const auto& vs = vertex.interface;
  const auto& fs = fragment.interface;
  if (fs.version == 100) check_invariance(vertex, fragment, diags);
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
        // GLSL ES 1.00 section 4.3.5 asks only that the vertex shader declare it: the program
        // links, and the fragment shader reads an undefined value.
        diags.warning(fs.path, in.line, in.column, "link-varying-unwritten",
                      fmt::format("varying '{}' is read here but {} never writes it, so its "
                                  "value is undefined",
                                  in.name, vs.path));
      }
    }
    if (in.storage == Storage::Uniform) {
      const auto* other = vs.find(Storage::Uniform, in.name);
      if (other == nullptr) continue;
      const auto here = fragment.uniform_structs.find(in.name);
      const auto there = vertex.uniform_structs.find(in.name);
      if (here != fragment.uniform_structs.end() && there != vertex.uniform_structs.end() &&
          here->second != there->second) {
        diags.error(fs.path, in.line, in.column, "link-uniform-mismatch",
                    fmt::format("uniform '{}' is '{}' here but '{}' in {}; {} requires the same "
                                "structure, with the same member names, types and precisions, in "
                                "both stages",
                                in.name, here->second, there->second, vs.path,
                                fs.version == 300 ? "GLSL ES 3.00 section 4.3.5"
                                                  : "GLSL ES 1.00 section 4.3.4"));
      } else if (other->type != in.type || other->precision != in.precision) {
        diags.error(
            fs.path, in.line, in.column, "link-uniform-mismatch",
            fmt::format(
                "uniform '{}' is {} {} here but {} {} in {}; {} requires the same type "
                "and precision in both stages",
                in.name, in.precision, in.type, other->precision, other->type, vs.path,
                fs.version == 300 ? "GLSL ES 3.00 section 4.3.5" : "GLSL ES 1.00 section 4.3.4"));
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

namespace {

std::string interpolation_of(const InterfaceVariable& v) {
  return v.interpolation.empty() ? "smooth" : v.interpolation;
}

std::string describe_members(const UniformBlock& b, bool std140_default) {
  std::string out = (std140_default && b.layout == "shared" ? "std140" : b.layout) + " {";
  for (const auto& m : b.members)
    out += fmt::format(" {}{}{} {};", m.precision, m.precision.empty() ? "" : " ", m.type, m.name);
  return out + " }";
}

}  // namespace

void check_es3_program_rules(const AstFacts& vertex, const AstFacts& fragment, bool std140_default,
                             Diagnostics& diags) {
  const auto& vs = vertex.interface;
  const auto& fs = fragment.interface;
  for (const auto& in : fs.variables) {
    if (in.storage != Storage::Varying) continue;
    const auto* out = vs.find(Storage::Varying, in.name);
    if (out == nullptr || interpolation_of(*out) == interpolation_of(in)) continue;
    diags.error(fs.path, in.line, in.column, "link-interpolation-mismatch",
                fmt::format("input '{}' is {} here but {} in {}; GLSL ES 3.00 section 4.3.9 "
                            "requires the same interpolation qualifier in both stages",
                            in.name, interpolation_of(in), interpolation_of(*out), vs.path));
  }
  for (const auto& block : fs.blocks) {
    const auto other = std::find_if(vs.blocks.begin(), vs.blocks.end(),
                                    [&](const UniformBlock& b) { return b.name == block.name; });
    if (other == vs.blocks.end()) continue;
    const std::string here = describe_members(block, std140_default),
                      there = describe_members(*other, std140_default);
    if (here == there) continue;
    diags.error(fs.path, block.line, block.column, "link-uniform-block-mismatch",
                fmt::format("uniform block '{}' is '{}' here but '{}' in {}; GLSL ES 3.00 section "
                            "4.3.7 requires the same members, types, precisions and layout",
                            block.name, here, there, vs.path));
  }
}

}  // namespace shadecheck::validator
