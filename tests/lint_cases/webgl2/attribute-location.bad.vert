#version 300 es
layout(location = 0) in vec4 a_Position;
layout(location = 15) in mat2 a_Transform;
void main() {
  gl_Position = a_Position + vec4(a_Transform[0], a_Transform[1]);
}
