#version 300 es
precision mediump float;
layout(location = 4) out vec4 color;
void main() {
  color = vec4(1.0);
}
