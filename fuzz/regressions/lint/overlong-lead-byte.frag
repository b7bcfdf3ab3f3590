// fuzz_lint found it: the bytes F0 89 90 96 (in the expression below) passed the UTF-8 check,
// which took any F0 for the lead of a four-byte sequence; Unicode's Table 3-7 allows only
// 90..BF after F0, so F0 89 is an overlong form. The lint rule then quoted the bytes in
// "character '...' is outside the GLSL ES source character set", and `lint --format json`
// failed with "[json.exception.type_error.316] invalid UTF-8 byte". Now refused as input.
precision mediump float;
uniform vec4 u_Color;
void main() {
  gl_FragColor = u_Color * âêñ;
}
