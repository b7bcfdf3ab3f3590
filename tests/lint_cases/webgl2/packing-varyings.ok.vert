#version 300 es
// OpenGL ES 3.0 guarantees 15 varying vectors.
in vec4 a_Position;
out vec4 v_Values[15];
void main() {
  gl_Position = a_Position;
  for (int i = 0; i < 15; ++i) v_Values[i] = a_Position;
}
