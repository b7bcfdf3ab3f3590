#version 300 es
#extension GL_OVR_multiview2 : enable
precision mediump float;
out vec4 fragColor;
void main() {
  fragColor = vec4(1.0);
}
