#version 300 es
precision mediump float;
// The prefix is reserved only at the start of a name.
#define my_webgl_scale 2.0
uniform float u_webgl_gain;
out vec4 fragColor;
void main() {
  fragColor = vec4(my_webgl_scale * u_webgl_gain);
}
