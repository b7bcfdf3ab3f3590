precision mediump float;
varying vec4 v_Color;
invariant v_Color;
invariant gl_FragCoord;
struct Light {
  vec3 color;
  highp vec3 direction;
};
uniform Light u_Light;
void main() {
  gl_FragColor = v_Color * gl_FragCoord + vec4(u_Light.color * u_Light.direction, 0.0);
}
