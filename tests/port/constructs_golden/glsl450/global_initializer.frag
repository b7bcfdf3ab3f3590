#version 450
// tests/port/constructs/global_initializer.frag: GLSL ES 1.00 fragment shader, ported to GLSL 4.50 by shadecheck 0.1.0 (-O0)
// gl_FragColor is written to 'fragColor', the output at location 0
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;
//   mediump: u_Scale

uniform float u_Scale;

layout(location = 0) out vec4 fragColor;
float halfScale;

void main()
{
    halfScale = u_Scale * 0.5;
    fragColor = vec4(halfScale + 0.25, 0.0, 0.0, 1.0);
}

