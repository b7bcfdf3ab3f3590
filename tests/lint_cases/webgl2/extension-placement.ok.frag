#version 300 es
// Directives and comments may come first; shader code may not.
#define USE_MULTIVIEW 1
#if USE_MULTIVIEW
#extension GL_OVR_multiview2 : enable
#endif
precision mediump float;
out vec4 fragColor;
void main() {
  fragColor = vec4(1.0);
}
