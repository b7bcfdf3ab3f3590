attribute vec4 a_Position;
varying vec4 v_Color;
void main() {
  v_Color = a_Position;
  gl_Position = a_Position;
}
