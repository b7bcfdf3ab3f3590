#version 120
// tests/port/constructs/invariant_fragcoord.frag: GLSL ES 1.00 fragment shader, ported to GLSL 1.20 by shadecheck 0.1.0 (-O0)
// precision qualifiers dropped (desktop GLSL ignores them): precision mediump float;

invariant gl_FragCoord;
void main()
{
    gl_FragColor = vec4(fract(gl_FragCoord.xy / vec2(16.0)), 0.0, 1.0);
}

