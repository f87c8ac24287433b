// The colour the vertex shader lit, as it arrives.
precision mediump float;
varying vec4 v_color;
void main() { gl_FragColor = vec4(v_color.rgb, 1.0); }
