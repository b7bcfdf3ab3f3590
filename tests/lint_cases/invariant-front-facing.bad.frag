precision mediump float;
invariant gl_FrontFacing;
void main() {
  gl_FragColor = gl_FrontFacing ? vec4(1.0) : vec4(0.0);
}
