// An environment map looked up along the interpolated normal.
precision mediump float;
uniform samplerCube u_Environment;
varying vec3 v_Normal;
void main() {
  gl_FragColor = textureCube(u_Environment, v_Normal);
}
