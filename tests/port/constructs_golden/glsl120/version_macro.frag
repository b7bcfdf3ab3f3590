#version 120
// tests/port/constructs/version_macro.frag: GLSL ES 1.00 fragment shader, ported to GLSL 1.20 by shadecheck 0.1.0 (-O0)
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;

void main()
{
    gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0);
}

