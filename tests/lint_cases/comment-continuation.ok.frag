// A backslash at the end of a line comment continues the comment onto the next line, as WebGL
// implementations and their conformance suite read it: the second line below is comment.
precision mediump float;
uniform vec4 u_Color; // the colour \
which the host sets
void main() {
  gl_FragColor = u_Color;
}
