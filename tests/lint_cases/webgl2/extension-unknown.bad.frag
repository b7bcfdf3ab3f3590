#version 300 es
#extension GL_ARB_gpu_shader5 : require
precision mediump float;
out vec4 fragColor;
void main() {
  fragColor = vec4(1.0);
}
