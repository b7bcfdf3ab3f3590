#version 300 es
// Sixteen attribute locations are the OpenGL ES 3.0 minimum: 0 to 15.
layout(location = 0) in vec4 a_Position;
layout(location = 13) in mat2 a_Transform;
layout(location = 15) in vec4 a_Offset;
void main() {
  gl_Position = a_Position + vec4(a_Transform[0], a_Transform[1]) + a_Offset;
}
