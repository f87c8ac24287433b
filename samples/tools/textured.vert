#version 300 es
// A shader to run from the command line with a texture: docs/tools.md's
// example of DATA.json's "textures" (samples/tools/textured.json).
uniform sampler2D s;
uniform samplerCube sky;
in vec2 uv;
in vec3 direction;
out vec4 color;
out vec4 mipmapped;
out vec4 reflected;
void main() {
    color = textureLod(s, uv, 0.0);
    mipmapped = textureLod(s, uv, 1.0);
    reflected = textureLod(sky, direction, 0.0);
    gl_Position = vec4(uv, 0.0, 1.0);
}
