#version 300 es
// The WebGL 2 port of ../PointLightedSphere_perFragment.vert: the same shader in GLSL ES 3.00,
// with in and out for attribute and varying.
layout(location = 0) in vec4 a_Position;
layout(location = 1) in vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
out vec4 v_Color;
out vec3 v_Normal;
out vec3 v_Position;
void main() {
  vec4 color = vec4(1.0, 1.0, 1.0, 1.0);
  gl_Position = u_MvpMatrix * a_Position;
  v_Position = vec3(u_ModelMatrix * a_Position);
  v_Normal = normalize(vec3(u_NormalMatrix * a_Normal));
  v_Color = color;
}
