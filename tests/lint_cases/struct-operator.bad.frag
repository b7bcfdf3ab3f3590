precision mediump float;
struct Material {
  float shininess;
};
void main() {
  Material m;
  m.shininess = 1.0;
  Material copy = +m;
  gl_FragColor = vec4(copy.shininess);
}
