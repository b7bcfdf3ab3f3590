attribute vec4 a_Position;
uniform sampler2D u_Height;
float height = texture2DLod(u_Height, vec2(0.5), 0.0).r;
float x = a_Position.x;
void main() {
  gl_Position = a_Position + vec4(height + x);
}
