#version 300 es
precision mediump float;
#extension GL_OVR_multiview2 : enable
out vec4 fragColor;
void main() {
  fragColor = vec4(1.0);
}
