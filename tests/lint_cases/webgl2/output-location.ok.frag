#version 300 es
precision mediump float;
// Four draw buffers are the OpenGL ES 3.0 minimum: locations 0 to 3.
layout(location = 0) out vec4 color;
layout(location = 1) out vec4 normal;
layout(location = 2) out vec4 extra[2];
void main() {
  color = vec4(1.0);
  normal = vec4(0.0);
  extra[0] = color;
  extra[1] = normal;
}
