precision mediump float;
#define SQUARE(x) ((x) * (x))
#define MIX3(a, b, c) SQUARE(a) + SQUARE(b) + SQUARE(c)
uniform float u;
void main() { float v = MIX3(u, SQUARE(u), 2.0); gl_FragColor = vec4(v); }
