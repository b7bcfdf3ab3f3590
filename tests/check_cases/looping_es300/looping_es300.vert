#version 300 es
in vec4 a_Position;
in vec4 a_Color;
in vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform vec3 u_LightColor;
uniform vec3 u_LightDirection;
out vec4 v_Color;
void main() {
  gl_Position = u_MvpMatrix * a_Position ;
  vec3 normal = normalize(vec3(a_Normal));
  float nDotL = max(dot(u_LightDirection, normal), 0.0);
  vec3 diffuse = u_LightColor * vec3(a_Color) * nDotL;
  v_Color = vec4(diffuse, a_Color.a);
}
