precision mediump float;
invariant gl_FragCoord;
void main() {
  gl_FragColor = gl_FrontFacing ? gl_FragCoord : vec4(0.0);
}
