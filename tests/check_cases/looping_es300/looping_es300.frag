#version 300 es
// A WebGL-legal fragment shader that runs for ever in practice: three inductive loops with
// constant bounds, 10^9 iterations a pixel. The check must time it out and go on.
precision mediump float;
in vec4 v_Color;
layout(location = 0) out vec4 fragColor;
void main() {
  float acc = v_Color.r;
  for (int i = 0; i < 1000; i++) {
    for (int j = 0; j < 1000; j++) {
      for (int k = 0; k < 1000; k++) {
        acc = sin(acc + v_Color.g);
      }
    }
  }
  fragColor = vec4(acc, v_Color.gba);
}
