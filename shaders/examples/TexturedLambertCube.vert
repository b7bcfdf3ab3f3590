// A textured cube lit per fragment by a directional light with ambient light: the vertex stage
// hands on the texture coordinate and the transformed normal.
attribute vec4 a_Position;
attribute vec4 a_Normal;
attribute vec2 a_TexCoord;
uniform mat4 u_MvpMatrix;
uniform mat4 u_NormalMatrix;
varying vec2 v_TexCoord;
varying vec3 v_Normal;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Normal = normalize(vec3(u_NormalMatrix * a_Normal));
  v_TexCoord = a_TexCoord;
}
