#version 300 es
// tests/port/constructs/invariant_fragcoord.frag: GLSL ES 1.00 fragment shader, ported to GLSL ES 3.00 by shadecheck 0.1.0 (-O0)
// gl_FragColor is written to 'fragColor', the output at location 0
precision mediump float;
precision mediump int;

layout(location = 0) out vec4 fragColor;

void main()
{
    fragColor = vec4(fract(gl_FragCoord.xy / vec2(16.0)), 0.0, 1.0);
}

