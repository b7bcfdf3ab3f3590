#version 300 es
precision mediump float;
out vec4 fragColor;
float fall(float x) {
  return x <= 0.0 ? 0.0 : fall(x - 1.0);
}
void main() {
  fragColor = vec4(fall(3.0));
}
