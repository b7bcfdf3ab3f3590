attribute vec4 a_Position;
varying vec4 v_Color;
void main() {
  gl_Position = a_Position;
}
