attribute vec4 a_Position;
attribute vec3 a_Normal;
varying vec3 v_Normal;
void main() {
  gl_Position = a_Position;
  v_Normal = a_Normal * 2.0 - 1.0;
}
