#version 450
// tests/port/constructs/invariant_input.frag: GLSL ES 1.00 fragment shader, ported to GLSL 4.50 by shadecheck 0.1.0 (-O0)
// gl_FragColor is written to 'fragColor', the output at location 0
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;
//   mediump: v_Color

in vec4 v_Color;
layout(location = 0) out vec4 fragColor;

void main()
{
    fragColor = v_Color;
}

