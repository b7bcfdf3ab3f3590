#version 300 es
layout(location = 0) in vec4 a_Position;
layout(location = 1) in vec4 a_Color;
layout(location = 2) in vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform vec3 u_LightColor;
uniform vec3 u_LightDirection;
out vec4 v_Color;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 normal = normalize(a_Normal.xyz);
  vec3 diffuse = u_LightColor * a_Color.rgb * dot(u_LightDirection, normal);
  v_Color = vec4(diffuse, a_Color.a);
}
