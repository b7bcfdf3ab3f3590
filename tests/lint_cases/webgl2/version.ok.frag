#version 300 es
// Comments may follow the version line.
precision mediump float;
out vec4 fragColor;
void main() {
  fragColor = vec4(1.0);
}
