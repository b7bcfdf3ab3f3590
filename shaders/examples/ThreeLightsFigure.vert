#version 300 es
// A low-polygon figure lit per fragment by three attenuated point lights (WebGL 2): the vertex
// stage hands on the world-space position and the transformed normal.
in vec4 a_Position;
in vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
out vec3 v_Position;
out vec3 v_Normal;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Position = vec3(u_ModelMatrix * a_Position);
  v_Normal = normalize(vec3(u_NormalMatrix * a_Normal));
}
