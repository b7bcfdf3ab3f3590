precision mediump float;
float attenuate(float d) {
  float d = d * 0.5;
  return d;
}
void main() {
  gl_FragColor = vec4(attenuate(1.0));
}
