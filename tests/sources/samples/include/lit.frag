#extension GL_GOOGLE_include_directive : enable
precision mediump float;
#include "chunks/lambert.glsl"
varying vec3 v_Normal;
void main() {
  gl_FragColor = vec4(vec3(lambert(normalize(v_Normal))) * AMBIENT_SCALE, 1.0);
}
