#version 300 es
// The WebGL 2 port of ../LightedCube_ambient.frag: the same shader in GLSL ES 3.00,
// with in for varying and an output declared at location 0 for gl_FragColor.
precision mediump float;
in vec4 v_Color;
layout(location = 0) out vec4 fragColor;
void main() {
  fragColor = v_Color;
}
