// Which shaders of one JavaScript, TypeScript or HTML file make a program together. A file with
// one vertex and one fragment shader is one program; otherwise a vertex shader goes with the
// fragment shader whose name says the same but for the stage (VSHADER_SOURCE with
// FSHADER_SOURCE, pickVertex with pickFragment, shader-vs with shader-fs). A name that comes
// round again (a bundle of modules) pairs its shaders in turn where the stages alternate.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "sources/host_file.h"

namespace shadecheck::sources {

struct NamedShader {
  ShaderStage stage;
  std::string name;  // the variable, property or element id; empty when it has none
};

struct ShaderPairing {
  struct Program {
    std::size_t vertex, fragment;  // indices into the shaders given
  };
  struct Unpaired {
    std::size_t shader;
    std::string reason;  // "no fragment shader in the file is named like 'pickVertex'"
  };
  std::vector<Program> programs;   // in the order of their vertex shaders
  std::vector<Unpaired> unpaired;  // in the order of the shaders
};

ShaderPairing pair_shaders(const std::vector<NamedShader>& shaders);

// The name with the words that tell the stage taken out, lower case, its words joined by '_':
// "VSHADER_SOURCE" and "FSHADER_SOURCE" give "source", "pickingVertex" gives "picking".
std::string name_without_stage(std::string_view name);

}  // namespace shadecheck::sources
