attribute vec4 a_Position;
varying vec4 v_Color;
uniform highp vec3 u_LightColor;
void main() {
  gl_Position = a_Position;
  v_Color = vec4(u_LightColor, 1.0);
}
