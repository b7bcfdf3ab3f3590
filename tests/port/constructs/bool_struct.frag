// A bool member of a uniform struct.
precision mediump float;
struct Light {
  bool on;
  vec3 color;
};
uniform Light u_Light;
void main() {
  gl_FragColor = u_Light.on ? vec4(u_Light.color, 1.0) : vec4(0.0, 0.0, 0.0, 1.0);
}
