#version 300 es
// Integer attributes (GLSL ES 3.00): a cell index and a layer per vertex.
in vec4 a_Position;
in ivec2 a_Cell;
in uint a_Layer;
out vec4 v_Color;
void main() {
  gl_Position = a_Position;
  v_Color = vec4(float(a_Cell.x) / 4.0, float(a_Cell.y) / 4.0, float(a_Layer) / 4.0, 1.0);
}
