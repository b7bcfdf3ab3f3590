#version 300 es
precision mediump float;
in vec2 v_TexCoord;
out vec4 fragColor;
void main() {
  fragColor = vec4(v_TexCoord, 0.0, 1.0);
}
