precision mediump float;
float brightness(struct Light { vec3 color; } light) {
  return light.color.r;
}
void main() {
  gl_FragColor = vec4(brightness(Light(vec3(1.0))));
}
