#version 300 es
precision mediump float;
layout(location = 0) out vec4 color;
out vec4 normal;
layout(location = 3) out vec4 extra[2];
void main() {
  color = vec4(1.0);
  normal = vec4(0.0);
  extra[0] = color;
  extra[1] = normal;
}
