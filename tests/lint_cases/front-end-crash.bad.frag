// glslang 12's preprocessor crashes on this unfinished recursive macro.
#define m(a)
#define a m((a)
a)
void main() {}
