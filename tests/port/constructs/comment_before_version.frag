// A comment before the version line, which ES 1.00 allows and ES 3.10 does not.
#version 100
precision mediump float;
uniform vec4 u_Color;
void main() {
  gl_FragColor = u_Color;
}
