precision mediump float;
invariant varying vec4 v_Color;
invariant gl_FragCoord;
void main() {
  gl_FragColor = v_Color + gl_FragCoord;
}
