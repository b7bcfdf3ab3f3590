// The shader's own overload of a built-in's name.
precision mediump float;
uniform vec3 u_Values;
float max(float a, float b, float c) {
  return max(max(a, b), c);
}
void main() {
  gl_FragColor = vec4(max(u_Values.x, u_Values.y, u_Values.z), max(u_Values.x, 0.5), 0.0, 1.0);
}
