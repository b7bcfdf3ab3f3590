// A textured, derivative-using fragment shader: lowp (the sampler's ES default and an explicit
// one), and GL_OES_standard_derivatives, which ES 1.00 needs and desktop GLSL has built in.
#extension GL_OES_standard_derivatives : enable
precision mediump float;
uniform sampler2D u_Sampler;
uniform lowp vec4 u_Tint;
varying vec2 v_TexCoord;
void main() {
  vec4 c = texture2D(u_Sampler, v_TexCoord);
  float e = fwidth(v_TexCoord.x);
  gl_FragColor = c * u_Tint + vec4(e);
}
