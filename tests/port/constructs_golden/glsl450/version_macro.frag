#version 450
// tests/port/constructs/version_macro.frag: GLSL ES 1.00 fragment shader, ported to GLSL 4.50 by shadecheck 0.1.0 (-O0)
// gl_FragColor is written to 'fragColor', the output at location 0
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;

layout(location = 0) out vec4 fragColor;

void main()
{
    fragColor = vec4(0.0, 1.0, 0.0, 1.0);
}

