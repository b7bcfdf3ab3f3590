#version 300 es
// WebGL 2 lays every uniform block out as std140, so a block declared with layout(std140) here
// and with no layout qualifier in the fragment shader is the same block.
layout(location = 0) in vec4 a_Position;
layout(std140) uniform Light {
  vec3 u_LightColor;
  float u_Intensity;
};
out vec3 v_Color;
void main() {
  gl_Position = a_Position;
  v_Color = u_LightColor * u_Intensity;
}
