// A torus lit per fragment by a spot light: the vertex stage hands the fragment stage the
// world-space position and normal, and the base colour.
attribute vec4 aPosition;
attribute vec4 aColor;
attribute vec4 aNormal;
uniform mat4 uModelViewProjection;
uniform mat4 uModel;
uniform mat4 uNormalMatrix;
varying vec4 vColor;
varying vec3 vNormal;
varying vec3 vWorldPosition;
void main() {
  gl_Position = uModelViewProjection * aPosition;
  vWorldPosition = vec3(uModel * aPosition);
  vNormal = normalize(vec3(uNormalMatrix * aNormal));
  vColor = aColor;
}
