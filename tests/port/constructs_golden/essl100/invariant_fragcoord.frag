#version 100
// tests/port/constructs/invariant_fragcoord.frag: GLSL ES 1.00 fragment shader, ported to GLSL ES 1.00 by shadecheck 0.1.0 (-O0)
invariant gl_FragCoord;
precision mediump float;
precision mediump int;

void main()
{
    gl_FragColor = vec4(fract(gl_FragCoord.xy / vec2(16.0)), 0.0, 1.0);
}

