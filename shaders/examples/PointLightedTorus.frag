precision mediump float;
uniform vec3 uLightColor;
uniform vec3 uLightPosition;
uniform vec3 uAmbient;
varying vec4 vColor;
varying vec3 vNormal;
varying vec3 vWorldPosition;
void main() {
  vec3 normal = normalize(vNormal);
  vec3 toLight = normalize(uLightPosition - vWorldPosition);
  float lambert = max(dot(toLight, normal), 0.0);
  vec3 lit = uLightColor * vColor.rgb * lambert + uAmbient * vColor.rgb;
  gl_FragColor = vec4(lit, vColor.a);
}
