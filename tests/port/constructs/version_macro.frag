// __VERSION__ is 100 in an ES 1.00 shader, whatever version the port is compiled as.
#if __VERSION__ == 100
precision mediump float;
void main() {
  gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0);
}
#else
no such shader
#endif
