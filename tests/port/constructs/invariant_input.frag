// An invariant fragment input, which GLSL ES 3.10 refuses.
precision mediump float;
invariant varying vec4 v_Color;
void main() {
  gl_FragColor = v_Color;
}
