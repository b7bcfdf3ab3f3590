#version 300 es
precision mediump float;
// Arrays may be assigned, compared and indexed; ?: and ',' may take anything but void, arrays
// and structs containing arrays.
struct Light {
  vec3 color;
  float power;
};
uniform bool u_Pick;
out vec4 fragColor;
void main() {
  float a[2] = float[2](1.0, 2.0);
  float b[2] = a;
  Light l1 = Light(vec3(1.0), 1.0), l2 = Light(vec3(0.5), 2.0);
  Light chosen = u_Pick ? l1 : l2;
  float x = (b[0] += 1.0, a[1]);
  float same = a == b ? 1.0 : 0.0;
  fragColor = vec4(chosen.color * chosen.power, x + same);
}
