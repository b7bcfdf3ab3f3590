// A backslash followed by a space does not continue a line comment: the next line is code.
precision mediump float;
uniform vec4 u_Color; // the colour \ 
which the host sets
void main() {
  gl_FragColor = u_Color;
}
