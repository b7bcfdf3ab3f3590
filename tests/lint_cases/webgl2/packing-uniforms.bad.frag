#version 300 es
precision mediump float;
// OpenGL ES 3.0 guarantees 224 fragment uniform vectors.
uniform vec4 u_Values[225];
out vec4 fragColor;
void main() {
  fragColor = u_Values[0];
}
