// LightedCube.js: a cube lit by a directional light, written the way the chapter's samples are
// Vertex shader program
var VSHADER_SOURCE =
  'attribute vec4 a_Position;\n' +
  'attribute vec4 a_Color;\n' +
  'attribute vec4 a_Normal;\n' +        // Normal
  'uniform mat4 u_MvpMatrix;\n' +
  'uniform vec3 u_LightColor;\n' +      // Light color
  'uniform vec3 u_LightDirection;\n' +  // world coordinate, normalized
  'uniform vec3 u_AmbientLight;\n' +    // declared, never used
  'varying vec4 v_Color;\n' +
  'void main() {\n' +
  '  gl_Position = u_MvpMatrix * a_Position ;\n' +
  '  vec3 normal = normalize(vec3(a_Normal));\n' +
  '  float nDotL = dot(u_LightDirection, normal);\n' +
  '  vec3 diffuse = u_LightColor * vec3(a_Color) * nDotL;\n' +
  '  v_Color = vec4(diffuse, a_Color.a);\n' +
  '}\n';

// Fragment shader program
var FSHADER_SOURCE =
  '#ifdef GL_ES\n' +
  'precision mediump float;\n' +
  '#endif\n' +
  'varying vec4 v_Color;\n' +
  'void main() {\n' +
  '  gl_FragColor = v_Color;\n' +
  '}\n';

function main() {
  var canvas = document.getElementById('webgl');
  var gl = getWebGLContext(canvas);
  if (!initShaders(gl, VSHADER_SOURCE, FSHADER_SOURCE)) {
    console.log('Failed to intialize shaders.');
    return;
  }
  gl.clearColor(0.0, 0.0, 0.0, 1.0);
}
