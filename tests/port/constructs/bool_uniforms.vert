// Bool uniforms, loose and in an array: spirv-val refuses OpTypeBool in uniform storage.
attribute vec4 a_Position;
uniform bool u_Lit;
uniform bvec2 u_Masks[2];
varying vec4 v_Color;
void main() {
  float lit = u_Lit ? 1.0 : 0.25;
  v_Color = vec4(lit, u_Masks[1].y ? 1.0 : 0.0, any(u_Masks[0]) ? 0.5 : 0.0, 1.0);
  gl_Position = a_Position;
}
