#version 300 es
// Lambert diffuse from three point lights held in parallel arrays, each attenuated by
// 1 / (c + l d + q d^2), plus ambient light. The host sets u_Exposure and u_Lit, which the
// lighting model does not own, in the scene's [uniforms].
precision highp float;
const int kLights = 3;
uniform vec3 u_LightPositions[kLights];
uniform vec3 u_LightColors[kLights];
uniform vec3 u_LightAttenuations[kLights];
uniform vec3 u_AmbientLight;
uniform vec4 u_BaseColor;
uniform float u_Exposure;
uniform bool u_Lit;
in vec3 v_Position;
in vec3 v_Normal;
out vec4 fragColor;
void main() {
  vec3 normal = normalize(v_Normal);
  vec3 color = u_AmbientLight * u_BaseColor.rgb;
  if (u_Lit) {
    for (int i = 0; i < kLights; ++i) {
      vec3 toLight = u_LightPositions[i] - v_Position;
      float d = length(toLight);
      float nDotL = max(dot(normalize(toLight), normal), 0.0);
      vec3 k = u_LightAttenuations[i];
      color += u_LightColors[i] * u_BaseColor.rgb * nDotL / (k.x + k.y * d + k.z * d * d);
    }
  }
  fragColor = vec4(color * u_Exposure, u_BaseColor.a);
}
