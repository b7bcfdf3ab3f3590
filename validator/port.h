// `shadecheck port`: GLSL ES 1.00 to desktop GLSL (1.20, 3.30, 4.50) or to GLSL ES 1.00/3.00
// again, through the compile path (lift, glslang, spirv-val, optional spirv-opt, spirv-val;
// validator/spirv.h) and SPIRV-Cross, with the host-visible interface kept and checked.
//
// What a port keeps: every attribute, uniform and varying by name and type, loose uniforms
// loose (OpenGL SPIR-V keeps them so; no struct, no renaming), mediump/lowp on ES targets. What
// it changes: gl_FragColor becomes an `out vec4` on targets that have no gl_FragColor, explicit
// locations and bindings are dropped (the source had none, and host code binds by name), the
// declarations follow the source's order, comments and #defines are gone. docs/port.md has it all.
//
// Checks on the ported text, before anyone writes it: lint it again for its target (ES 1.00
// under the WebGL 1 rules, since SPIRV-Cross's output after spirv-opt can break Appendix A),
// compile and reflect it with glslang for its target, and compare that reflection with the
// source's. The driver's compile and link in a context of the target's version is
// runner/program_check.h's compile_and_link, which the caller runs (GL never runs here);
// gl_context_for says which context.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/diagnostic.h"
#include "validator/interface.h"
#include "validator/source.h"
#include "validator/spirv.h"

namespace shadecheck::validator {

enum class PortTarget { Glsl120, Glsl330, Glsl450, Essl100, Essl300 };

std::optional<PortTarget> port_target_from_name(std::string_view name);  // "glsl330", ...
std::string_view to_string(PortTarget target);                           // "glsl330", ...
std::string_view port_target_names();  // "glsl120|glsl330|glsl450|essl100|essl300", for messages
std::string_view language_name(PortTarget target);  // "GLSL 3.30", "GLSL ES 1.00"
bool is_es(PortTarget target);
int glsl_version(PortTarget target);  // 120, 330, 450, 100, 300
// Targets without gl_FragColor (3.30, 4.50, ES 3.00) write this `out vec4` at location 0 instead.
inline constexpr std::string_view kPortFragColor = "fragColor";

// The GL context a port is compiled and linked in (runner/program_check.h): core profile for
// 3.30 and 4.50, so that Mesa refuses what the core profile removed; compatibility for 1.20 and
// for the ES targets, which desktop Mesa compiles through ARB_ES2_compatibility /
// ARB_ES3_compatibility.
struct GlContextNeed {
  bool core = false;
  int major = 2;
  int minor = 1;
};
GlContextNeed gl_context_for(PortTarget target);

// The version named in the ported text's header comment.
std::string_view port_tool_version();

struct PortOptions {
  PortTarget target = PortTarget::Glsl330;
  // None by default: the output keeps the shader's own local variables, names and arithmetic.
  // spirv-opt's performance passes fold them into single expressions with numbered temporaries
  // and fuse a * b + c into fma() on targets that have it, which rounds differently.
  Optimization optimization = Optimization::None;
};

struct PortedShader {
  std::string path;  // the source's, as given
  Stage stage = Stage::Vertex;
  PortTarget target = PortTarget::Glsl330;
  std::string text;  // the ported source, ready to compile
  // What the fragment shader writes for gl_FragColor: "gl_FragColor" (1.20, ES 1.00) or
  // "fragColor"; empty for a vertex shader or one that writes gl_FragData.
  std::string frag_color;
  ShaderInterface interface;  // the port's, as glslang reflects the ported text
};

// Ports one shader. nullopt, with errors in diags, when the source does not compile (the
// front end's and compile_to_spirv's rules), SPIRV-Cross fails ("port-cross"), the port does
// not lint or compile for its target ("port-lint"), or the interface did not survive
// ("port-interface"). Warnings may come with a result.
std::optional<PortedShader> port_shader(const SourceFile& source, const PortOptions& options,
                                        Diagnostics& diags);

struct PortedProgram {
  PortedShader vertex;
  PortedShader fragment;
};

// Ports both stages and checks what the program adds: every varying the fragment shader reads
// is declared by the vertex port with the same type, and glslang links the two ports for the
// target ("port-link"). Ready to be drawn: DrawRequest's sources can be the two texts, with the
// same attribute, uniform and varying names as the source program.
std::optional<PortedProgram> port_program(const SourceFile& vertex, const SourceFile& fragment,
                                          const PortOptions& options, Diagnostics& diags);

}  // namespace shadecheck::validator
