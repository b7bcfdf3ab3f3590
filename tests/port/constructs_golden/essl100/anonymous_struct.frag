#version 100
// tests/port/constructs/anonymous_struct.frag: GLSL ES 1.00 fragment shader, ported to GLSL ES 1.00 by shadecheck 0.1.0 (-O0)
precision mediump float;
precision mediump int;

uniform struct {
    float level;
    vec3 tint;
} u_Fog;

void main()
{
    gl_FragColor = vec4(u_Fog.tint * u_Fog.level, 1.0);
}

