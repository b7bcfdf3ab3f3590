#version 120
// tests/port/constructs/comment_continuation.vert: GLSL ES 1.00 vertex shader, ported to GLSL 1.20 by shadecheck 0.1.0 (-O0)

attribute vec4 a_Position;

void main()
{
    gl_Position = a_Position;
}

