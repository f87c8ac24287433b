// expect error: 'u' flattens into 2000000 interface entries, over the limit maxReflectionEntries
#version 300 es
struct S { vec4 a; float b[3]; };
uniform S u[1000000];
in float a;
void main() { gl_Position = vec4(u[int(a)].a); }
