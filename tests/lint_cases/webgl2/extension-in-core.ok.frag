#version 300 es
// gl_FragDepth, dFdx and textureLod are core in GLSL ES 3.00: no directive needed.
precision mediump float;
uniform sampler2D u_Sampler;
in vec2 v_TexCoord;
out vec4 fragColor;
void main() {
  gl_FragDepth = 0.5;
  fragColor = textureLod(u_Sampler, v_TexCoord, 0.0) + vec4(dFdx(v_TexCoord), 0.0, 0.0);
}
