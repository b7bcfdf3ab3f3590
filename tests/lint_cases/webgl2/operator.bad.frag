#version 300 es
precision mediump float;
struct Samples {
  float weights[2];
};
uniform bool u_Pick;
out vec4 fragColor;
void nothing() {}
void main() {
  float a[2] = float[2](1.0, 2.0);
  float b[2] = float[2](3.0, 4.0);
  float chosen[2] = u_Pick ? a : b;
  Samples s = Samples(a), t = Samples(b);
  Samples u = u_Pick ? s : t;
  float last[2] = (nothing(), a);
  fragColor = vec4(chosen[0], u.weights[1], last[0], 1.0);
}
