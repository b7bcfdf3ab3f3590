// The same program with every ';' in place.
precision mediump float;
uniform vec4 u_Color;
varying float v_Shade;
void main() {
  vec4 color = u_Color * v_Shade;
  gl_FragColor = color;
}
