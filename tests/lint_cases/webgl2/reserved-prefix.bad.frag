#version 300 es
precision mediump float;
#define webgl_scale 2.0
uniform float _webgl_gain;
out vec4 fragColor;
void main() {
  fragColor = vec4(webgl_scale * _webgl_gain);
}
