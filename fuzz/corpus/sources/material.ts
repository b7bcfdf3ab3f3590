const material = new ShaderMaterial({
  vertexShader: /* glsl */ `void main() { gl_Position = vec4(0.0); }`,
  fragmentShader: glsl`precision mediump float;
void main() { gl_FragColor = vec4(${1}); }`,
} as Options);
const fs: string = ['precision mediump float;', 'void main() { gl_FragColor = vec4(1.0); }'].join('\n');
