precision mediump float;
float attenuate(float d) {
  float scaled = d * 0.5;
  {
    float d = scaled;  // a nested block is a scope of its own
    scaled = d;
  }
  for (int d = 0; d < 1; d++) {
    scaled += 0.0;
  }
  return scaled;
}
void main() {
  gl_FragColor = vec4(attenuate(1.0));
}
