#version 120
// tests/port/constructs/bool_struct.frag: GLSL ES 1.00 fragment shader, ported to GLSL 1.20 by shadecheck 0.1.0 (-O0)
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;

struct Light
{
    bool on;
    vec3 color;
};

uniform Light u_Light;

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
    gl_FragColor = _22;
}

