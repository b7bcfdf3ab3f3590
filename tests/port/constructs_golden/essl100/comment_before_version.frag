#version 100
// tests/port/constructs/comment_before_version.frag: GLSL ES 1.00 fragment shader, ported to GLSL ES 1.00 by shadecheck 0.1.0 (-O0)
precision mediump float;
precision mediump int;

uniform vec4 u_Color;

void main()
{
    gl_FragColor = u_Color;
}

