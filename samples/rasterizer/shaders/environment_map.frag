// The reflection vector of cube_map_texgen.vert looks up the environment.
precision mediump float;
uniform samplerCube s_environment;
varying vec3 v_texcoord;
void main() { gl_FragColor = textureCube(s_environment, v_texcoord); }
