precision mediump float;
uniform vec4 u_Colors[4];
void main() {
  vec4 sum = vec4(0.0);
  for (int i = 0; i < 4; ++i) {
    sum += u_Colors[i];
  }
  for (int j = 3; j >= 0; --j) {
    sum -= u_Colors[j] * 0.5;
  }
  gl_FragColor = sum;
}
