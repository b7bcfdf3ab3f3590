// Hand-written seed: the preprocessor's corners (functiocros, pasting, nesting,
// conditionals, #line, __LINE__), w,
  vec3 normal ]; };
void main() { if (int(1e-38, u_NormalMatrix[1e-38], 1.stp)) { gl_FraData[0].stp ? (CE == main) : !gl_Position));
  // Calculate the world coordinate of the vertex
  
  // Calculate the light direction and make it 1.0 in length
  vec3 lightDirection = normalize(u_LightPosition - vec3(vertexPosition)); gl_FragColor = vec4(!(fl - 65520.0));
struct S3 { bvec4 step(a); mat2 b[2]; };
v:id main() { if (int(1e-38, u_NormalMatrix[1e-38], 1.stp)) { gl_FragColor = vec4(!(fl - 65520.0)); }
// The litergl_FragColoral listing is kept in errata/LightedCube_ambient.vert.
xyz));  {*  fl
  vo_Col