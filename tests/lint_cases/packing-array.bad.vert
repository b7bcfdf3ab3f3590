attribute vec4 a_Position;
// 129 floats in one array need 129 consecutive rows of one column.
uniform float u_Weights[129];
void main() {
  gl_Position = a_Position * u_Weights[0] * u_Weights[128];
}
