// A faceted figure lit per vertex by a directional light, with ambient light.
attribute vec4 aPosition;
attribute vec4 aColor;
attribute vec4 aNormal;
uniform mat4 uModelViewProjection;
uniform mat4 uNormalMatrix;
uniform vec3 uLightColor;
uniform vec3 uLightDirection;
uniform vec3 uAmbient;
varying vec4 vColor;
void main() {
  gl_Position = uModelViewProjection * aPosition;
  vec3 normal = normalize(vec3(uNormalMatrix * aNormal));
  float lambert = max(dot(uLightDirection, normal), 0.0);
  vColor = vec4(uLightColor * aColor.rgb * lambert + uAmbient * aColor.rgb, aColor.a);
}
