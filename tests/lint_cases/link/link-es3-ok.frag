#version 300 es
precision mediump float;
// The precision of an input need not match its output's (GLSL ES 3.00 section 4.3.9).
layout(std140) uniform Light {
  highp vec3 u_LightDirection;
  highp vec3 u_LightColor;
};
in lowp vec3 v_Color;
flat in int v_Face;
out vec4 fragColor;
void main() {
  fragColor = vec4(v_Color + u_LightColor * 0.0, float(v_Face));
}
