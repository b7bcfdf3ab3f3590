#version 300 es
precision mediump float;
// GLSL ES 3.00 takes a backslash before a new-line as a line continuation.
#define TINT(c) \
  (c * 0.5)
out vec4 fragColor;
void main() {
  fragColor = vec4(TINT(1.0));
}
