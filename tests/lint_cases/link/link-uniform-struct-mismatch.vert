attribute vec4 a_Position;
struct Light {
  vec4 position;
  vec4 color;
};
uniform Light u_Light;
void main() {
  gl_Position = a_Position + u_Light.position;
}
