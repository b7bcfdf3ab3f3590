attribute vec4 a_Position;
uniform float u_Scale;
float scale = u_Scale;
float doubled = 2.0 * scale;
float wave = sin(doubled);
float chosen = u_Scale > 0.0 ? doubled : wave;
int units = gl_MaxVertexAttribs;
void main() {
  gl_Position = a_Position * (chosen + float(units));
}
