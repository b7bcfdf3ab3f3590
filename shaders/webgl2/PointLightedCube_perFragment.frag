#version 300 es
// The WebGL 2 port of ../PointLightedCube_perFragment.frag: the same shader in GLSL ES 3.00,
// with in for varying and an output declared at location 0 for gl_FragColor.
precision mediump float;
uniform vec3 u_LightColor;
uniform vec3 u_LightPosition;
uniform vec3 u_AmbientLight;
in vec3 v_Normal;
in vec3 v_Position;
in vec4 v_Color;
layout(location = 0) out vec4 fragColor;
void main() {
  vec3 normal = normalize(v_Normal);
  vec3 lightDirection = normalize(u_LightPosition - v_Position);
  float nDotL = max(dot( lightDirection, normal), 0.0);
  vec3 diffuse = u_LightColor * v_Color.rgb * nDotL;
  vec3 ambient = u_AmbientLight * v_Color.rgb;
  fragColor = vec4(diffuse + ambient, v_Color.a);
}
