#version 300 es
// A shadow sampler and a 3D texture from the command line: docs/tools.md's
// example of DATA.json's other targets (samples/tools/shadow.json).
uniform highp sampler2DShadow s;
uniform highp sampler3D v;
in vec3 p;
out float lit;
out vec4 volume;
void main() { lit = texture(s, p); volume = texture(v, vec3(p.xy, 0.75)); gl_Position = vec4(p, 1.0); }
