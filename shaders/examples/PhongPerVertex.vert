// Phong per vertex with a directional light: diffuse, a highlight from reflect() on the lit
// side, and ambient, all in the vertex stage (Gouraud shading).
attribute vec4 a_Position;
attribute vec4 a_Normal;
attribute vec4 a_Color;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
uniform vec3 u_LightDirection;
uniform vec3 u_LightColor;
uniform vec3 u_AmbientLight;
uniform vec3 u_EyePosition;
uniform vec3 u_SpecularColor;
uniform float u_Shininess;
varying vec4 v_Color;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 position = vec3(u_ModelMatrix * a_Position);
  vec3 normal = normalize(vec3(u_NormalMatrix * a_Normal));
  float nDotL = max(dot(u_LightDirection, normal), 0.0);
  vec3 diffuse = u_LightColor * a_Color.rgb * nDotL;
  vec3 toEye = normalize(u_EyePosition - position);
  vec3 reflected = reflect(-u_LightDirection, normal);
  float spec = 0.0;
  if (nDotL > 0.0) spec = pow(max(dot(reflected, toEye), 0.0), u_Shininess);
  vec3 specular = u_LightColor * u_SpecularColor * spec;
  vec3 ambient = u_AmbientLight * a_Color.rgb;
  v_Color = vec4(diffuse + specular + ambient, a_Color.a);
}
