// A line comment that a backslash continues onto the next line, as WebGL reads it.
attribute vec4 a_Position; // the next line is part of this comment \
uniform float u_Unused
void main() {
  gl_Position = a_Position;
}
