// A declaration whose ';' is missing: the error is at the end of that statement (line 7), not
// at the next token glslang stops on (gl_FragColor, line 8).
precision mediump float;
uniform vec4 u_Color;
varying float v_Shade;
void main() {
  vec4 color = u_Color * v_Shade
  gl_FragColor = color;
}
