// expect error: variable 'a' needs 4294967296 temporary registers
// 65536 * 65536 elements: a product that wraps to 0 in 32 bits.
#version 430
in float idx;
void main() {
  int i = int(idx);
  float a[65536][65536];
  a[i][i] = 1.0;
  gl_Position = vec4(a[i][i + 1]);
}
