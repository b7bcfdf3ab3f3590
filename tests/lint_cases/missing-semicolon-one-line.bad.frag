// A whole shader on one line, as an editor or a JavaScript string hands it over: the ';' missing
// before the '}' is reported there, not at the first pair of words on the line.
precision mediump float; void main() { gl_FragColor = vec4(1.0) }
