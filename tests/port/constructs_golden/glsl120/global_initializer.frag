#version 120
// tests/port/constructs/global_initializer.frag: GLSL ES 1.00 fragment shader, ported to GLSL 1.20 by shadecheck 0.1.0 (-O0)
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;
//   mediump: u_Scale

uniform float u_Scale;

float halfScale;

void main()
{
    halfScale = u_Scale * 0.5;
    gl_FragColor = vec4(halfScale + 0.25, 0.0, 0.0, 1.0);
}

