#version 300 es
precision mediump float;
uniform Light {
  highp vec3 u_LightColor;
  highp float u_Intensity;
};
in vec3 v_Color;
out vec4 fragColor;
void main() {
  fragColor = vec4(v_Color * u_LightColor * u_Intensity, 1.0);
}
