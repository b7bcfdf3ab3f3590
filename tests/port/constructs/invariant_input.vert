attribute vec4 a_Position;
invariant varying vec4 v_Color;
void main() {
  v_Color = a_Position * 0.5 + 0.5;
  gl_Position = a_Position;
}
