// Texture unit 0 through texture_enable.vert's coordinates, mipmapped (the
// level of detail comes from the quad's derivatives), with grid lines one
// pixel wide at every distance, drawn with fwidth.
#extension GL_OES_standard_derivatives : enable
precision mediump float;
uniform sampler2D s_texture0;
varying vec4 v_texcoord[2];
void main() {
  vec2 cells = v_texcoord[0].xy * 4.0;
  vec2 distance = abs(fract(cells - 0.5) - 0.5) / fwidth(cells);
  float line = 1.0 - min(min(distance.x, distance.y), 1.0);
  gl_FragColor = mix(texture2D(s_texture0, v_texcoord[0].xy), vec4(1.0, 0.85, 0.2, 1.0), line);
}
