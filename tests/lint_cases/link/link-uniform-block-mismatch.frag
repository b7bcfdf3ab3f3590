#version 300 es
precision mediump float;
layout(std140) uniform Transform {
  highp mat4 u_Model;
  highp vec2 u_Scale;
};
out vec4 fragColor;
void main() {
  fragColor = vec4(u_Scale, u_Model[0][0], 1.0);
}
