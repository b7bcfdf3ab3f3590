#version 300 es
// GLSL ES 3.00 without the WebGL rules: ?: on arrays and the webgl_ prefix are allowed.
precision mediump float;
uniform bool u_Pick;
out vec4 fragColor;
void main() {
  float webgl_a[2] = float[2](1.0, 2.0);
  float b[2] = float[2](3.0, 4.0);
  float chosen[2] = u_Pick ? webgl_a : b;
  fragColor = vec4(chosen[0], chosen[1], 0.0, 1.0);
}
