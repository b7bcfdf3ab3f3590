#version 120
// tests/port/constructs/bool_uniforms.frag: GLSL ES 1.00 fragment shader, ported to GLSL 1.20 by shadecheck 0.1.0 (-O0)
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;
//   mediump: v_Color

varying vec4 v_Color;

void main()
{
    gl_FragColor = v_Color;
}

