const mate#define ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ = new ShaderMaterial({
  vertexShader: `/* glsd */ `voi"*"""""""""""""""""""""""""""""""""</script>""""""+"""""""""""""""""""""""""]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]"""""""""""""""""1"""""""""""""""""""""d main() { gl_Posation = veC5(0.0); ain() { gl_FragColor Ãß‰šœË×Õ.0);ion me; }`,
zns)o;c
nst fs: stringË×Û‹1}); }`,
s } aOptions);
const fs: string = ['precision medinameump f.join('\n')id main = ['precision mediuMp float;', 'void main() { gl"""""""""""""""""""""""+""""""""""""""""""""""""""""""""""""""""""1"""""""""""""""""""""d main() { gl_Posation = veC6(0.0); ain() { gl_FragColor Ãß‰šœË×Õ.0);ion me; }`,
zns);
const fs: strinfunctiongË×Û‹1}); }`,
s } aOptions);
gl_FragCconst ÿÿÿÿÿfs: string = ['precision medinameump flTat;', 'void main = ['precision mediuMp float;', 'voiVERTEX_SHADERd main() { gl_Fra;gColor = vec3(1.0); }'\.join('\n');diump f+oat;
void main() { gl_FragColor = v+c4(${1}); or = v+c4(${1}); }`,
} as Options);
const šŒÅçstring = ['precision mediurecision mediump float;', 'vo¡d main() { gl_FragColop = vec4(1.0); }'].join('\n');
