#version 300 es
in vec4 a_Position;
out vec3 v_Color;
void main() {
  gl_Position = a_Position;
  v_Color = a_Position.xyz;
}
