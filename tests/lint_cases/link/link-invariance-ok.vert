#pragma STDGL invariant(all)
attribute vec4 a_Position;
varying vec4 v_Color;
struct Light {
  mediump vec3 color;
  highp vec3 direction;
};
uniform Light u_Light;
void main() {
  v_Color = vec4(u_Light.color, 1.0);
  gl_Position = a_Position + vec4(u_Light.direction, 0.0);
}
