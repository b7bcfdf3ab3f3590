// The last statement of a block with its ';'.
precision mediump float;
void main() {
  gl_FragColor = vec4(1.0);
}
