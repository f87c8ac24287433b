// expect error: 'AAA' : undeclared identifier
// A macro that names itself is expanded once and then left alone.
#define AAA BBB
#define BBB (1.0 + AAA)
#define F(x) F(x) + x
void main() {
  gl_Position = vec4(AAA) + vec4(F(2.0));
}
