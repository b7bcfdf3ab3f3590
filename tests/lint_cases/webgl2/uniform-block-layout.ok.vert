#version 300 es
layout(std140) uniform Lights {
  vec4 color;
};
uniform Palette {
  vec4 colors[1024];
};
in vec4 a_Position;
void main() {
  gl_Position = a_Position + color + colors[0];
}
