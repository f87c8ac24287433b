// A shader with a mobile precision bug: the wave's phase is a mediump
// value near 20000, where half precision steps by 16, so on a GPU that
// computes mediump at half precision the smooth wave breaks into a dozen
// flat bands. On a desktop, where everything is highp, it looks right.
precision mediump float;
varying vec2 v_uv;
void main() {
  float x = v_uv.x * 200.0 + 20000.0;
  float wave = 0.5 + 0.5 * sin(x * 0.05 + sin(v_uv.y * 6.2831853) * 4.0);
  gl_FragColor = vec4(wave, 0.6 * wave, 1.0 - wave, 1.0);
}
