#version 120
// tests/port/constructs/builtin_overload.frag: GLSL ES 1.00 fragment shader, ported to GLSL 1.20 by shadecheck 0.1.0 (-O0)
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;
//   mediump: u_Values

uniform vec3 u_Values;

float max_(float a, float b, float c)
{
    return max(max(a, b), c);
}

void main()
{
    float param = u_Values.x;
    float param_1 = u_Values.y;
    float param_2 = u_Values.z;
    gl_FragColor = vec4(max_(param, param_1, param_2), max(u_Values.x, 0.5), 0.0, 1.0);
}

