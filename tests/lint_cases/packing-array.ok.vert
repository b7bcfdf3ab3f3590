attribute vec4 a_Position;
// 128 floats fill one column of the 128 rows; three more such arrays would fit beside it.
uniform float u_Weights[128];
void main() {
  gl_Position = a_Position * u_Weights[0] * u_Weights[127];
}
