#version 120
// tests/port/constructs/anonymous_struct.frag: GLSL ES 1.00 fragment shader, ported to GLSL 1.20 by shadecheck 0.1.0 (-O0)
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;

uniform struct {
    float level;
    vec3 tint;
} u_Fog;

void main()
{
    gl_FragColor = vec4(u_Fog.tint * u_Fog.level, 1.0);
}

