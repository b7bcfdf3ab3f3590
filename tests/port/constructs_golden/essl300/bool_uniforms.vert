#version 300 es
// tests/port/constructs/bool_uniforms.vert: GLSL ES 1.00 vertex shader, ported to GLSL ES 3.00 by shadecheck 0.1.0 (-O0)

uniform bool u_Lit;
uniform bvec2 u_Masks[2];

in vec4 a_Position;
out vec4 v_Color;

void main()
{
    float lit = (u_Lit) ? 1.0 : 0.25;
    v_Color = vec4(lit, float(u_Masks[1].y), any(u_Masks[0]) ? 0.5 : 0.0, 1.0);
    gl_Position = a_Position;
}

