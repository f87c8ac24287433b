// For lanevm profile and lanevm trace: a shader that diverges. Each vertex
// adds up as many lights as its a_lights says, and only the vertices that
// face the first light get a highlight.
uniform mat4 u_mvp;
uniform vec3 u_light_dir[4];
attribute vec4 a_position;
attribute vec3 a_normal;
attribute float a_lights;
varying vec4 v_color;

void main() {
  vec3 n = normalize(a_normal);
  float diffuse = 0.0;
  for (int i = 0; i < 4; i++) {
    if (float(i) >= a_lights) break;
    diffuse += max(dot(n, u_light_dir[i]), 0.0);
  }
  float facing = dot(n, u_light_dir[0]);
  vec3 color = vec3(0.1 + diffuse);
  if (facing > 0.5) {
    color += vec3(pow(facing, 16.0));
  }
  v_color = vec4(color, 1.0);
  gl_Position = u_mvp * a_position;
}
