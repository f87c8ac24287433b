// expect error: macro expansion produces more than maxPreprocessorTokens
// Arguments are expanded before they are substituted: 2^28 copies of x.
#define f(x) x x
attribute float x;
void main() { gl_Position = vec4(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(f(x))))))))))))))))))))))))))))); }
