#version 120
// tests/port/constructs/comment_before_version.frag: GLSL ES 1.00 fragment shader, ported to GLSL 1.20 by shadecheck 0.1.0 (-O0)
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;
//   mediump: u_Color

uniform vec4 u_Color;

void main()
{
    gl_FragColor = u_Color;
}

