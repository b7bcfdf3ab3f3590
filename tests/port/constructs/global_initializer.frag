// A global initializer that reads a uniform: WebGL runs it before main().
precision mediump float;
uniform float u_Scale;
float halfScale = u_Scale * 0.5;
const float kBias = 0.25;
void main() {
  gl_FragColor = vec4(halfScale + kBias, 0.0, 0.0, 1.0);
}
