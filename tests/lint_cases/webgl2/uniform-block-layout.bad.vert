#version 300 es
layout(shared) uniform Lights {
  vec4 color;
};
layout(packed) uniform Material {
  vec4 tint;
};
uniform Palette {
  vec4 colors[1025];
};
in vec4 a_Position;
void main() {
  gl_Position = a_Position + color + tint + colors[0];
}
