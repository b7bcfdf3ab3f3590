#version 300 es
// tests/port/constructs/bool_uniforms.frag: GLSL ES 1.00 fragment shader, ported to GLSL ES 3.00 by shadecheck 0.1.0 (-O0)
// gl_FragColor is written to 'fragColor', the output at location 0
precision mediump float;
precision mediump int;

in vec4 v_Color;
layout(location = 0) out vec4 fragColor;

void main()
{
    fragColor = v_Color;
}

