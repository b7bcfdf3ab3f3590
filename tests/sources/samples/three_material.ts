import { RawShaderMaterial } from 'three';

const glsl = String.raw;

export const material = new RawShaderMaterial({
  uniforms: { u_Time: { value: 0 } },
  vertexShader: /* glsl */ `
    uniform mat4 projectionMatrix;
    uniform mat4 modelViewMatrix;
    attribute vec3 position;
    attribute vec2 uv;
    varying vec2 v_Uv;
    void main() {
      v_Uv = uv;
      gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
    }
  `,
  fragmentShader: glsl`
    precision mediump float;
    uniform float u_Time;
    varying vec2 v_Uv;
    void main() {
      gl_FragColor = vec4(v_Uv, 0.5 + 0.5 * sin(u_Time), 1.0);
    }
  `,
});

export function tinted(strength: number): string {
  return `precision mediump float;
void main() { gl_FragColor = vec4(${strength}); }`;
}
