attribute vec4 a_Position;
attribute vec4 a_Color;
attribute vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform vec3 u_LightColor;
uniform vec3 u_LightDirection;
uniform vec3 u_AmbientLight;
varying vec4 v_Color;
void main() {
  gl_Position = u_MvpMatrix * a_Position ;
  vec3 normal = normalize(vec3(a_Normal));
  float nDotL = dot(u_LightDirection, normal);
  vec3 diffuse = u_LightColor * vec3(a_Color) * nDotL;
  v_Color = vec4(diffuse, a_Color.a);
}
