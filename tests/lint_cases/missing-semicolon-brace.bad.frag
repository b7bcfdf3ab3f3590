// The last statement of a block without its ';': the error is at the end of that statement
// (line 5), not at the closing brace glslang stops on (line 6).
precision mediump float;
void main() {
  gl_FragColor = vec4(1.0)
}
