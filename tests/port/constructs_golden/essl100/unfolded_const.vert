#version 100
// tests/port/constructs/unfolded_const.vert: GLSL ES 1.00 vertex shader, ported to GLSL ES 1.00 by shadecheck 0.1.0 (-O0)

attribute vec4 a_Position;

void main()
{
    mat2 m = mat2(vec2(0.5, 0.0) * vec2(2.0, 0.0), vec2(0.0, 0.5) * vec2(0.0, 2.0));
    float c = 0.5;
    gl_Position = a_Position * vec4(m[0].x, 1.0, c, 1.0);
}

