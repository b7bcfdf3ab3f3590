#version 300 es
precision mediump int;
out highp vec4 fragColor;
void main() {
  fragColor = vec4(1.0);
}
