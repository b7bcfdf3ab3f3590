#version 310 es
precision mediump float;
out vec4 fragColor;
void main() {
  fragColor = vec4(1.0);
}
