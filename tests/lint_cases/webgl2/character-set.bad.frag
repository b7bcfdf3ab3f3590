#version 300 es
precision mediump float;
out vec4 fragColor;
void main() {
  float x = 1.0; // comments may hold anything: café \ $
  fragColor = vec4(x) $ ;
}
