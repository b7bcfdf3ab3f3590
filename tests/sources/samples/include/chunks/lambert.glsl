uniform vec3 u_LightDirection;
float lambert(vec3 normal) {
  return max(dot(u_LightDirection, normal), 0.0) * u_Strength;
}
