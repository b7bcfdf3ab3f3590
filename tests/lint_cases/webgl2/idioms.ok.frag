#version 300 es
// What WebGL 2 shaders commonly do, all of it allowed: integer types and bit operations,
// texture(), textureLod(), texelFetch(), textureSize(), flat inputs, several outputs, switch,
// while loops, loops with a non-constant bound, indexing with a variable, uniform blocks.
precision highp float;
precision highp int;
uniform sampler2D u_Sampler;
uniform highp usampler2D u_Ids;
uniform lowp sampler2DArray u_Layers;
uniform mediump sampler3D u_Volume;
uniform mediump sampler2DShadow u_Shadow;
uniform int u_Count;
layout(std140) uniform Material {
  vec4 u_Tint;
  mat3 u_Basis;
  float u_Weights[4];
} material;
in vec3 v_Normal;
in vec2 v_TexCoord;
flat in int v_Id;
centroid in vec4 v_Edge;
layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 fragNormal;
layout(location = 2) out uvec4 fragId;
void main() {
  uvec4 id = texelFetch(u_Ids, ivec2(v_Id & 0xff, v_Id >> 8), 0);
  ivec2 size = textureSize(u_Sampler, 0);
  vec4 color = texture(u_Sampler, v_TexCoord) + textureLod(u_Sampler, v_TexCoord, 1.0);
  color += texture(u_Layers, vec3(v_TexCoord, 1.0)) + texture(u_Volume, v_Edge.xyz);
  float lit = texture(u_Shadow, vec3(v_TexCoord, 0.5));
  float sum = 0.0;
  for (int i = 0; i < u_Count; ++i) sum += material.u_Weights[i % 4];
  int steps = 0;
  while (steps < 3) ++steps;
  switch (v_Id % 3) {
    case 0:
      color.r += 0.1;
      break;
    default:
      color.g += float(steps);
  }
  uint bits = floatBitsToUint(sum) ^ (id.x << 3u) | uint(size.x);
  fragColor = color * material.u_Tint * lit;
  fragNormal = vec4(material.u_Basis * normalize(v_Normal), 1.0);
  fragId = uvec4(bits, id.yzw);
}
