#extension GL_GOOGLE_include_directive : enable
#include "cycle.frag"
void main() {}
