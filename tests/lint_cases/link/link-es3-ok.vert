#version 300 es
layout(location = 0) in vec4 a_Position;
layout(location = 1) in vec3 a_Normal;
uniform mat4 u_MvpMatrix;
layout(std140) uniform Light {
  vec3 u_LightDirection;
  vec3 u_LightColor;
};
out vec3 v_Color;
flat out int v_Face;
// An invariant output needs no invariant input: GLSL ES 3.00 fragment inputs cannot be.
invariant gl_Position;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Color = u_LightColor * max(dot(u_LightDirection, normalize(a_Normal)), 0.0);
  v_Face = gl_VertexID / 4;
}
