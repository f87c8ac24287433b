// expect ok
// Three nested 64-trip loops: each is short enough to unroll, their product is not.
#version 300 es
in vec4 p;
void main() {
  vec4 acc = vec4(0.0);
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j)
      for (int k = 0; k < 64; ++k)
        acc += p * float(i + j * k);
  gl_Position = acc;
}
