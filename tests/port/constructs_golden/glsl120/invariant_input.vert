#version 120
// tests/port/constructs/invariant_input.vert: GLSL ES 1.00 vertex shader, ported to GLSL 1.20 by shadecheck 0.1.0 (-O0)

attribute vec4 a_Position;
invariant varying vec4 v_Color;

void main()
{
    vec4 _14 = a_Position * 0.5;
    vec4 _15 = vec4(0.5);
    vec4 _16 = _14 + _15;
    v_Color = _16;
    gl_Position = a_Position;
}

