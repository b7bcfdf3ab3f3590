// gl_FragCoord declared invariant, which GLSL ES 3.10 refuses on an input.
precision mediump float;
invariant gl_FragCoord;
void main() {
  gl_FragColor = vec4(fract(gl_FragCoord.xy / 16.0), 0.0, 1.0);
}
