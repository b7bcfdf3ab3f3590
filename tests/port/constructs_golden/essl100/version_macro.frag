#version 100
// tests/port/constructs/version_macro.frag: GLSL ES 1.00 fragment shader, ported to GLSL ES 1.00 by shadecheck 0.1.0 (-O0)
precision mediump float;
precision mediump int;

void main()
{
    gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0);
}

