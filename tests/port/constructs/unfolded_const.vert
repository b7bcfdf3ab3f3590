// A const local whose initializer WebGL folds and glslang does not.
attribute vec4 a_Position;
void main() {
  const mat2 m = matrixCompMult(mat2(0.5), mat2(2.0));
  const float c = (0.2, 0.5);
  gl_Position = a_Position * vec4(m[0].x, 1.0, c, 1.0);
}
