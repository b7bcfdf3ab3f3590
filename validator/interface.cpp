#include "validator/interface.h"

#include <algorithm>

namespace shadecheck::validator {

std::string_view to_string(Storage storage) {
  switch (storage) {
    case Storage::Attribute:
      return "attribute";
    case Storage::Uniform:
      return "uniform";
    case Storage::Varying:
      return "varying";
    case Storage::Output:
      return "output";
  }
  return "uniform";
}

const InterfaceVariable* ShaderInterface::find(Storage storage, const std::string& name) const {
  for (const auto& v : variables) {
    if (v.storage == storage && v.name == name) return &v;
  }
  return nullptr;
}

ProgramInterface combine(const ShaderInterface& vertex, const ShaderInterface& fragment) {
  ProgramInterface program;
  auto merge = [&](const ShaderInterface& shader, bool is_vertex) {
    for (const auto& v : shader.variables) {
      // A fragment output is the program's result, nothing the host binds a value to.
      if (v.storage == Storage::Output) continue;
      auto it = std::find_if(program.variables.begin(), program.variables.end(),
                             [&](const ProgramVariable& p) {
                               return p.variable.storage == v.storage && p.variable.name == v.name;
                             });
      if (it == program.variables.end()) {
        program.variables.push_back({v, false, false, false, false});
        it = std::prev(program.variables.end());
      }
      (is_vertex ? it->in_vertex : it->in_fragment) = true;
      (is_vertex ? it->used_in_vertex : it->used_in_fragment) = v.statically_used;
    }
  };
  merge(vertex, true);
  merge(fragment, false);
  return program;
}

}  // namespace shadecheck::validator
