#version 300 es
precision mediump float;
// A WebGL 1 name as a macro of the shader's own is fine: the preprocessor replaces it.
#define texture2D texture
uniform sampler2D u_Sampler;
in vec2 v_TexCoord;
layout(location = 0) out vec4 fragColor;
void main() {
  fragColor = texture2D(u_Sampler, v_TexCoord);
}
