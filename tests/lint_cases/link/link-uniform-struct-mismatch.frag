precision mediump float;
struct Light {
  vec4 color;
  vec4 position;
};
uniform Light u_Light;
void main() {
  gl_FragColor = u_Light.color;
}
