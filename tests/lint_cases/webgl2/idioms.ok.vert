#version 300 es
layout(location = 0) in vec4 a_Position;
layout(location = 1) in vec3 a_Normal;
layout(location = 2) in ivec2 a_Id;
uniform mat4 u_MvpMatrix;
layout(std140) uniform Lights {
  vec3 u_LightDirection;
  float u_Ambient;
  mat4 u_Model;
};
out vec3 v_Normal;
flat out int v_Id;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Normal = normalize(mat3(u_Model) * a_Normal);
  v_Id = a_Id.x ^ (a_Id.y << 2);
}
