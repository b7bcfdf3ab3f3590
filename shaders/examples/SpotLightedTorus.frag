// A spot light's cone with a smooth edge, Lambert's diffuse term inside it, and ambient light.
precision mediump float;
uniform vec3 uSpotPosition;
uniform vec3 uSpotDirection;
uniform float uCosInner;
uniform float uCosOuter;
uniform vec3 uSpotColor;
uniform vec3 uAmbient;
varying vec4 vColor;
varying vec3 vNormal;
varying vec3 vWorldPosition;
void main() {
  vec3 normal = normalize(vNormal);
  vec3 toLight = normalize(uSpotPosition - vWorldPosition);
  float lambert = max(dot(toLight, normal), 0.0);
  float cone = smoothstep(uCosOuter, uCosInner, dot(-toLight, uSpotDirection));
  vec3 lit = uSpotColor * vColor.rgb * lambert * cone + uAmbient * vColor.rgb;
  gl_FragColor = vec4(lit, vColor.a);
}
