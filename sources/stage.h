// How a shader's stage is told from what surrounds it: a name (VSHADER_SOURCE, vertexShader,
// vs / FSHADER_SOURCE, fragmentShader, fs), a marker comment (/* glsl: vertex */), a script
// element's type, and, last, what the text writes (gl_Position or gl_FragColor).
#pragma once

#include <optional>
#include <string_view>

#include "sources/host_file.h"

namespace shadecheck::sources {

// The stage a variable, property or element id names; nullopt when it names none or both.
std::optional<ShaderStage> stage_from_name(std::string_view name);

struct Marker {
  std::optional<ShaderStage> stage;  // `/* glsl */` marks a shader without saying its stage
};

// A comment that marks the literal after it as GLSL: `/* glsl */`, `/* glsl: vertex */`,
// `// glsl fragment`. nullopt for any other comment.
std::optional<Marker> parse_marker(std::string_view comment);

// A script element's type: x-shader/x-vertex, x-shader/x-fragment, or another type that names
// a shader or GLSL (nullopt inside when it does not say which stage). nullopt outside for a
// type that is not a shader's.
std::optional<std::optional<ShaderStage>> stage_from_script_type(std::string_view type);

// Whether the type is one a browser runs as JavaScript (no type, text/javascript, module, ...).
bool is_javascript_type(std::string_view type);

// The stage the text's writes say: gl_Position is the vertex shader's output, gl_FragColor
// and gl_FragData the fragment shader's. nullopt when it writes neither or both.
std::optional<ShaderStage> stage_from_outputs(std::string_view text);

}  // namespace shadecheck::sources
