#version 300 es
// The WebGL 2 port of ../PointLightedCube_animation.vert: the same shader in GLSL ES 3.00,
// with in and out for attribute and varying.
layout(location = 0) in vec4 a_Position;
layout(location = 2) in vec4 a_Color;
layout(location = 1) in vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
uniform vec3 u_LightColor;
uniform vec3 u_LightPosition;
uniform vec3 u_AmbientLight;
out vec4 v_Color;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 normal = normalize(vec3(u_NormalMatrix * a_Normal));
  vec4 vertexPosition = u_ModelMatrix * a_Position;
  vec3 lightDirection = normalize(u_LightPosition - vec3(vertexPosition));
  float nDotL = max(dot( lightDirection, normal), 0.0);
  vec3 diffuse = u_LightColor * a_Color.rgb * nDotL;
  vec3 ambient = u_AmbientLight * a_Color.rgb;
  v_Color = vec4(diffuse + ambient, a_Color.a);
}
