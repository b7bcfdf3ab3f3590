// The interface a shader or program presents to the host: attributes, uniforms and varyings,
// with the type and precision the host code relies on.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "validator/source.h"

namespace shadecheck::validator {

enum class Storage { Attribute, Uniform, Varying };

std::string_view to_string(Storage storage);

struct InterfaceVariable {
  std::string name;
  Storage storage = Storage::Uniform;
  std::string type;       // GLSL spelling: "vec3", "mat4", "sampler2D", "float[4]", "struct Light"
  std::string precision;  // "highp", "mediump", "lowp", or "" where the type has none (bool)
  // Packing entries (Appendix A section 7): one {rows, columns} per member, arrays multiply rows.
  std::vector<std::pair<int, int>> packing;
  int struct_depth = 0;             // nesting depth of struct types (WebGL allows up to 4)
  bool statically_used = false;     // appears in a function body that main() can reach
  bool statically_written = false;  // assigned somewhere (varyings in the vertex stage)
  int line = 0;                     // declaration, 1-based
  int column = 0;
};

struct ShaderInterface {
  std::string path;
  Stage stage = Stage::Vertex;
  std::vector<InterfaceVariable> variables;
  bool writes_frag_color = false;
  bool writes_frag_data = false;

  const InterfaceVariable* find(Storage storage, const std::string& name) const;
};

// A program's interface: each variable with the stages that declare and use it.
struct ProgramVariable {
  InterfaceVariable variable;  // from the stage that declares it first (vertex, then fragment)
  bool in_vertex = false;
  bool in_fragment = false;
  bool used_in_vertex = false;
  bool used_in_fragment = false;
};

struct ProgramInterface {
  std::vector<ProgramVariable> variables;
};

ProgramInterface combine(const ShaderInterface& vertex, const ShaderInterface& fragment);

}  // namespace shadecheck::validator
