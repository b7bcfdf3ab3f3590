// A uniform of an anonymous struct type.
precision mediump float;
uniform struct {
  float level;
  vec3 tint;
} u_Fog;
void main() {
  gl_FragColor = vec4(u_Fog.tint * u_Fog.level, 1.0);
}
