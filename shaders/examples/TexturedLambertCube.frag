// Lambert diffuse and ambient light, both of the texel's colour.
precision mediump float;
uniform sampler2D u_Sampler;
uniform vec3 u_LightColor;
uniform vec3 u_LightDirection;
uniform vec3 u_AmbientLight;
varying vec2 v_TexCoord;
varying vec3 v_Normal;
void main() {
  vec4 texel = texture2D(u_Sampler, v_TexCoord);
  vec3 normal = normalize(v_Normal);
  float nDotL = max(dot(u_LightDirection, normal), 0.0);
  vec3 diffuse = u_LightColor * texel.rgb * nDotL;
  vec3 ambient = u_AmbientLight * texel.rgb;
  gl_FragColor = vec4(diffuse + ambient, texel.a);
}
