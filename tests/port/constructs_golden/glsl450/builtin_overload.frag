#version 450
// tests/port/constructs/builtin_overload.frag: GLSL ES 1.00 fragment shader, ported to GLSL 4.50 by shadecheck 0.1.0 (-O0)
// gl_FragColor is written to 'fragColor', the output at location 0
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;
//   mediump: u_Values

uniform vec3 u_Values;

layout(location = 0) out vec4 fragColor;

float max_(float a, float b, float c)
{
    return max(max(a, b), c);
}

void main()
{
    float param = u_Values.x;
    float param_1 = u_Values.y;
    float param_2 = u_Values.z;
    fragColor = vec4(max_(param, param_1, param_2), max(u_Values.x, 0.5), 0.0, 1.0);
}

