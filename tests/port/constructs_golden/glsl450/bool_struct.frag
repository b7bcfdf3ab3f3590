#version 450
// tests/port/constructs/bool_struct.frag: GLSL ES 1.00 fragment shader, ported to GLSL 4.50 by shadecheck 0.1.0 (-O0)
// gl_FragColor is written to 'fragColor', the output at location 0
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;

struct Light
{
    bool on;
    vec3 color;
};

uniform Light u_Light;

layout(location = 0) out vec4 fragColor;

void main()
{
    vec4 _22;
    if (u_Light.on)
    {
        _22 = vec4(u_Light.color, 1.0);
    }
    else
    {
        _22 = vec4(0.0, 0.0, 0.0, 1.0);
    }
    fragColor = _22;
}

