#version 300 es
uniform Block0 {
  vec4 value0;
};
uniform Block1 {
  vec4 value1;
};
uniform Block2 {
  vec4 value2;
};
uniform Block3 {
  vec4 value3;
};
uniform Block4 {
  vec4 value4;
};
uniform Block5 {
  vec4 value5;
};
uniform Block6 {
  vec4 value6;
};
uniform Block7 {
  vec4 value7;
};
uniform Block8 {
  vec4 value8;
};
uniform Block9 {
  vec4 value9;
};
uniform Block10 {
  vec4 value10;
};
uniform Block11 {
  vec4 value11;
};
uniform Block12 {
  vec4 value12;
};
layout(std140) uniform Palette {
  vec4 colors[1025];
};
void main() {
  gl_Position = value0 + value1 + value2 + value3 + value4 + value5 + value6 + value7 + value8 + value9 + value10 + value11 + value12 + colors[0];
}
