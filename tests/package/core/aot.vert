// The core consumer's vertex shader, compiled ahead of time (PackageTest.cmake).
uniform mat4 u_mvp;
attribute vec4 a_position;
varying float v_depth;
void main() {
  gl_Position = u_mvp * a_position;
  v_depth = gl_Position.z * 0.5;
}
