#version 300 es
#extension GL_OVR_multiview : require
in vec4 a_Position;
void main() {
  gl_Position = a_Position;
}
