#version 300 es
#extension GL_EXT_frag_depth : require
#extension GL_OES_standard_derivatives : enable
precision mediump float;
in vec2 v_TexCoord;
out vec4 fragColor;
void main() {
  gl_FragDepth = 0.5;
  fragColor = vec4(dFdx(v_TexCoord), 0.0, 1.0);
}
