// expect error: gl_MaxVertexUniformVectors exceeded: the shader uses 100000000 uniform vectors
#version 300 es
uniform B { float x[100000000]; } b;
in float a;
void main() { gl_Position = vec4(b.x[int(a)]); }
