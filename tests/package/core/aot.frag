// The core consumer's fragment shader: a colour from the varying.
precision mediump float;
varying float v_depth;
void main() { gl_FragColor = vec4(v_depth, 1.0 - v_depth, 0.5, 1.0); }
