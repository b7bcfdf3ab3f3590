// A per-vertex matrix (instancing without instancing: each vertex carries its transform).
attribute vec4 a_Position;
attribute mat4 a_Model;
attribute mat2 a_Shear;
attribute vec4 a_Color;
varying vec4 v_Color;
void main() {
  gl_Position = a_Model * a_Position;
  v_Color = vec4(a_Shear * a_Color.xy, a_Color.zw);
}
