#version 300 es
in float a_x;
out float v_r;
void main() {
  float x = a_x;
  while (x >= 0.0) { x += 1.0; if (x > 1e30) x = 0.0; }
  v_r = x;
}
