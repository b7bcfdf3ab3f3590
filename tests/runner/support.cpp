#include "support.h"

#include <glm/gtc/matrix_transform.hpp>

#include "scene/mesh.h"

namespace shadecheck::runner::testing {

glm::mat4 cube_mvp() {
  return glm::perspective(glm::radians(30.0F), 1.0F, 1.0F, 100.0F) *
         glm::lookAt(glm::vec3(3, 3, 7), glm::vec3(0), glm::vec3(0, 1, 0));
}

const char* const kPassVertex = R"(#version 100
attribute vec4 a_Position;
attribute vec4 a_Color;
uniform mat4 u_MvpMatrix;
varying vec4 v_Color;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Color = a_Color;
}
)";

DrawRequest cube_request(const std::string& fragment_source) {
  DrawRequest request;
  request.vertex_source = kPassVertex;
  request.fragment_source = fragment_source;
  request.vertex_file = "pass.vert";
  request.fragment_file = "test.frag";
  request.mesh = scene::make_cube(1.0F, glm::vec4(1, 0, 0, 1));
  request.attributes = {{"a_Position", MeshStream::Position}, {"a_Color", MeshStream::Color}};
  request.uniforms = {{"u_MvpMatrix", UniformValue::of(cube_mvp())}};
  request.width = 400;
  request.height = 400;
  request.clear_color = {0.1F, 0.2F, 0.3F, 1.0F};
  return request;
}

bool has(const Diagnostics& diagnostics, Severity severity, const std::string& rule,
         const std::string& text) {
  for (const Diagnostic& d : diagnostics.items())
    if (d.severity == severity && d.rule == rule && d.message.find(text) != std::string::npos)
      return true;
  return false;
}

std::string dump(const Diagnostics& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics.items())
    out += std::string(to_string(d.severity)) + " " + d.file + ":" + std::to_string(d.line) + ":" +
           std::to_string(d.column) + " [" + d.rule + "] " + d.message + "\n";
  return out;
}

}  // namespace shadecheck::runner::testing
