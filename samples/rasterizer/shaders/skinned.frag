// The skinned figure: lit per fragment from its skinned normal, and fogged
// by window depth (gl_FragCoord.z).
precision mediump float;
uniform vec3 u_light_direction;   // towards the light, normalised, eye space
uniform vec4 u_color;
uniform vec4 u_fog_color;
uniform vec2 u_fog_range;         // window depths where the fog starts and is complete
varying vec3 v_normal;
void main() {
  float diffuse = max(dot(normalize(v_normal), u_light_direction), 0.0);
  vec3 lit = u_color.rgb * (0.3 + 0.7 * diffuse);
  float fog = clamp((gl_FragCoord.z - u_fog_range.x) / (u_fog_range.y - u_fog_range.x), 0.0, 1.0);
  gl_FragColor = vec4(mix(lit, u_fog_color.rgb, fog), 1.0);
}
