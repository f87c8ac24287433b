// expect error: variable 'a' needs 100000000 temporary registers, over the limit maxTemporaryRegisters
// A size that once overflowed to a single register, so that a[6] read the 1.0 written to a[5].
attribute float idxf;
void main() {
  int idx = int(idxf);
  float a[100000000];
  a[idx] = 1.0;
  gl_Position = vec4(a[idx + 1]);
}
