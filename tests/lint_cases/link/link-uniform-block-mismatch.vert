#version 300 es
in vec4 a_Position;
layout(std140) uniform Transform {
  mat4 u_Model;
  float u_Scale;
};
void main() {
  gl_Position = u_Model * a_Position * u_Scale;
}
