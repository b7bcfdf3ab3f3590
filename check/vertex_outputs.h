// Which of a program's varyings hold the vertex outputs the reference computes, so that the
// captured values are compared with them whatever the program calls them.
#pragma once

#include <string>

namespace shadecheck::check {

// By the [bindings] semantics world_normal, world_position and vertex_color; the chapter's
// names unless the scene binds others. An empty name: the program has no such output.
struct VertexOutputNames {
  std::string normal = "v_Normal";      // normalize(vec3(u_NormalMatrix * a_Normal))
  std::string position = "v_Position";  // vec3(u_ModelMatrix * a_Position)
  std::string color = "v_Color";        // the lit colour (per vertex) or the base colour
};

}  // namespace shadecheck::check
