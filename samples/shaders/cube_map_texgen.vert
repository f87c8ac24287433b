// Seed: "Texcoords Generation" -- a cube-map reflection vector for environment mapping.
uniform mat4 u_mvp_matrix;
uniform mat4 u_modelview_matrix;
uniform mat3 u_normal_matrix;

attribute vec4 a_position;
attribute vec3 a_normal;

varying vec3 v_texcoord;   // reflection vector: a cube-map texture coordinate

// position is the normalized position coordinate in eye space,
// normal is the normalized normal coordinate in eye space;
// returns the reflection vector as a vec3 texture coordinate.
vec3 cube_map(vec3 position, vec3 normal)
{
    return reflect(position, normal);
}

void main()
{
    vec3 eye_position = normalize((u_modelview_matrix * a_position).xyz);
    vec3 normal = normalize(u_normal_matrix * a_normal);
    v_texcoord = cube_map(eye_position, normal);
    gl_Position = u_mvp_matrix * a_position;
}
