precision mediump float;
uniform vec4 u_Tint;
varying vec4 v_Color;
void main() {
  gl_FragColor = vec4(v_Color.x - v_Color.y, v_Color.z, u_Tint.w, 1.0);
}
