// Round point sprites from gl_PointCoord; the corners are discarded.
precision mediump float;
varying vec4 v_front_color;
void main() {
  vec2 p = gl_PointCoord - vec2(0.5);
  if (dot(p, p) > 0.25) discard;
  gl_FragColor = vec4(v_front_color.rgb * (1.0 - 1.6 * dot(p, p)), 1.0);
}
