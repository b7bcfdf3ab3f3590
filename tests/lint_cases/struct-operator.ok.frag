precision mediump float;
struct Material {
  float shininess;
};
void main() {
  Material m;
  m.shininess = 1.0;
  Material copy = m;
  float s = +m.shininess + -copy.shininess;
  gl_FragColor = vec4(m == copy ? s : 0.0);
}
