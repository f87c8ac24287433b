// Seed: the texture-enable example, first form: array indices are literals.
#define NUM_TEXTURES 2

uniform mat4 tex_matrix[NUM_TEXTURES];         // texture matrices
uniform bool enable_tex[NUM_TEXTURES];         // texture enables
uniform bool enable_tex_matrix[NUM_TEXTURES];  // texture matrix enables
uniform mat4 u_mvp_matrix;

attribute vec4 a_position;
attribute vec4 a_texcoord0;   // available if enable_tex[0] is true
attribute vec4 a_texcoord1;   // available if enable_tex[1] is true

varying vec4 v_texcoord[NUM_TEXTURES];

void main()
{
    v_texcoord[0] = vec4(0.0, 0.0, 0.0, 1.0);
    // is texture 0 enabled
    if (enable_tex[0])
    {
        // is texture matrix 0 enabled
        if (enable_tex_matrix[0])
            v_texcoord[0] = tex_matrix[0] * a_texcoord0;
        else
            v_texcoord[0] = a_texcoord0;
    }

    v_texcoord[1] = vec4(0.0, 0.0, 0.0, 1.0);
    // is texture 1 enabled
    if (enable_tex[1])
    {
        // is texture matrix 1 enabled
        if (enable_tex_matrix[1])
            v_texcoord[1] = tex_matrix[1] * a_texcoord1;
        else
            v_texcoord[1] = a_texcoord1;
    }

    gl_Position = u_mvp_matrix * a_position;
}
