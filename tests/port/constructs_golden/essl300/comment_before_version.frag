#version 300 es
// tests/port/constructs/comment_before_version.frag: GLSL ES 1.00 fragment shader, ported to GLSL ES 3.00 by shadecheck 0.1.0 (-O0)
// gl_FragColor is written to 'fragColor', the output at location 0
precision mediump float;
precision mediump int;

uniform vec4 u_Color;

layout(location = 0) out vec4 fragColor;

void main()
{
    fragColor = u_Color;
}

