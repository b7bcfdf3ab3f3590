#version 100
// tests/port/constructs/invariant_input.frag: GLSL ES 1.00 fragment shader, ported to GLSL ES 1.00 by shadecheck 0.1.0 (-O0)
precision mediump float;
precision mediump int;

invariant varying vec4 v_Color;

void main()
{
    gl_FragColor = v_Color;
}

