// expect error: test.glsl:8:1: error: 'undeclared' : undeclared identifier
// #line renumbers what follows, with expressions; the error names the new line.
#line (2 + 3) 0
#define A(x) x
void main() {
  gl_Position = A(
    undeclared);
}
