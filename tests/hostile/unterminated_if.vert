// expect error: 3:1: error: #if, #ifdef or #ifndef without a matching #endif
// One error for the #if, not another for the end of the file.
#if 1
void main() { gl_Position = vec4(0.0); }
