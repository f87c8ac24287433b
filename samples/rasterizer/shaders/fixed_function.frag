// The GLES 1.1 fixed-function fragment path for fixed_function.vert: the
// lit colour modulated by texture unit 0, the user clip plane as a
// discard, and fog by the factor the vertex shader computed.
precision mediump float;
uniform sampler2D s_texture0;
uniform vec4 u_fog_color;
varying vec4 v_front_color;
varying vec4 v_texcoord[2];
varying float v_fog_factor;
varying float v_ucp_factor;
void main() {
  if (v_ucp_factor < 0.0) discard;
  vec4 color = v_front_color * texture2D(s_texture0, v_texcoord[0].xy);
  gl_FragColor = vec4(mix(u_fog_color.rgb, color.rgb, v_fog_factor), 1.0);
}
