// Seed: the texture-enable example, second form: array indices are const int
// variables, which are constant integral expressions (GLSL ES 1.00 Appendix A).
#define NUM_TEXTURES 2

const int c_zero = 0;
const int c_one = 1;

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
    v_texcoord[c_zero] = vec4(float(c_zero), float(c_zero), float(c_zero), float(c_one));
    // is texture 0 enabled
    if (enable_tex[c_zero])
    {
        // is texture matrix 0 enabled
        if (enable_tex_matrix[c_zero])
            v_texcoord[c_zero] = tex_matrix[c_zero] * a_texcoord0;
        else
            v_texcoord[c_zero] = a_texcoord0;
    }

    v_texcoord[c_one] = vec4(float(c_zero), float(c_zero), float(c_zero), float(c_one));
    // is texture 1 enabled
    if (enable_tex[c_one])
    {
        // is texture matrix 1 enabled
        if (enable_tex_matrix[c_one])
            v_texcoord[c_one] = tex_matrix[c_one] * a_texcoord1;
        else
            v_texcoord[c_one] = a_texcoord1;
    }

    gl_Position = u_mvp_matrix * a_position;
}
