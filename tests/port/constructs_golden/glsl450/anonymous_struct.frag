#version 450
// tests/port/constructs/anonymous_struct.frag: GLSL ES 1.00 fragment shader, ported to GLSL 4.50 by shadecheck 0.1.0 (-O0)
// gl_FragColor is written to 'fragColor', the output at location 0
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;

uniform struct {
    float level;
    vec3 tint;
} u_Fog;

layout(location = 0) out vec4 fragColor;

void main()
{
    fragColor = vec4(u_Fog.tint * u_Fog.level, 1.0);
}

