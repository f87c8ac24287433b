// The skinned figure: spot-lit, textured and fogged per fragment. Its
// vertex shader, the seed's skinning.vert, gives only the skinned normal,
// so the eye-space position comes back from gl_FragCoord through the
// inverse projection; the spot light is the seed's spot_light.vert
// formula; the texture is looked up by that position (a stripe pattern
// wrapped around the figure); fog goes by window depth.
precision highp float;
uniform mat4 u_inverse_projection;
uniform vec4 u_viewport;          // x, y, width, height
uniform vec2 u_depth_range;       // near, far
uniform mat3 u_normal_matrix;     // model to eye, for the skinned normal
uniform vec4 u_light_position;    // eye space
uniform vec3 u_spot_direction;    // eye space, normalised
uniform float u_spot_cutoff;      // degrees
uniform float u_spot_exponent;
uniform vec3 u_attenuation;       // K0, K1, K2
uniform vec4 u_ambient;
uniform vec4 u_diffuse;
uniform sampler2D s_texture;
uniform vec4 u_fog_color;
uniform vec2 u_fog_range;         // window depths where the fog starts and is complete
varying vec3 v_normal;
void main() {
  vec3 ndc = vec3((gl_FragCoord.xy - u_viewport.xy) / u_viewport.zw,
                  (gl_FragCoord.z - u_depth_range.x) / (u_depth_range.y - u_depth_range.x)) * 2.0 - 1.0;
  vec4 eye = u_inverse_projection * vec4(ndc, 1.0);
  eye /= eye.w;
  vec3 normal = normalize(u_normal_matrix * v_normal);
  vec3 toLight = u_light_position.xyz - eye.xyz;
  float d = length(toLight);
  toLight /= d;
  float attenuation = 1.0 / dot(vec3(1.0, d, d * d), u_attenuation);
  float spot = dot(-toLight, u_spot_direction);
  attenuation *= spot >= cos(radians(u_spot_cutoff)) ? pow(spot, u_spot_exponent) : 0.0;
  vec4 texel = texture2D(s_texture, vec2(atan(normal.x, normal.z) * 0.5, eye.y * 2.0));
  vec3 lit = texel.rgb * (u_ambient.rgb + attenuation * max(dot(normal, toLight), 0.0) * u_diffuse.rgb);
  float fog = clamp((gl_FragCoord.z - u_fog_range.x) / (u_fog_range.y - u_fog_range.x), 0.0, 1.0);
  gl_FragColor = vec4(mix(lit, u_fog_color.rgb, fog), 1.0);
}
