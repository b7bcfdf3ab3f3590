#version 300 es
precision mediump float;
flat in vec3 v_Color;
out vec4 fragColor;
void main() {
  fragColor = vec4(v_Color, 1.0);
}
