precision mediump float;
struct Light {
  vec3 color;
};
float brightness(Light light) {
  return light.color.r;
}
void main() {
  gl_FragColor = vec4(brightness(Light(vec3(1.0))));
}
