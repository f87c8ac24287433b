// expect error: 'a' : undeclared identifier
// Mutually recursive macros whose argument list runs past the expansion:
// Debian's glslang 12 recursed on this until its stack overflowed.
#define m(a) a
#define a m((a)
void main() {
  gl_Position = vec4(a));
}
