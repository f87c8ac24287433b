// Seed: "Vertex Skinning" -- each vertex is transformed by a weighted blend of
// up to four matrices taken from a matrix palette.
#define NUM_MATRICES 32        // 32 bones in the palette

const int c_zero = 0;
const int c_one = 1;
const int c_two = 2;
const int c_three = 3;

uniform mat4 u_mvp_matrix;
// The palette holds the rotation and translation of each bone as a 3x4
// matrix: three vec4 rows per matrix.
uniform vec4 matrix_palette[NUM_MATRICES * 3];

attribute vec4 a_position;
attribute vec3 a_normal;
attribute vec4 a_matrix_indices;   // four palette indices, as floats
attribute vec4 a_matrix_weights;   // four weights that sum to one

varying vec3 v_normal;

void skin_position(in vec4 position, float m_wt, int m_indx, inout vec4 skinned)
{
    vec4 tmp;
    tmp.x = dot(position, matrix_palette[m_indx]);
    tmp.y = dot(position, matrix_palette[m_indx + c_one]);
    tmp.z = dot(position, matrix_palette[m_indx + c_two]);
    tmp.w = position.w;
    skinned += m_wt * tmp;
}

void skin_normal(in vec3 normal, float m_wt, int m_indx, inout vec3 skinned)
{
    vec3 tmp;
    tmp.x = dot(normal, matrix_palette[m_indx].xyz);
    tmp.y = dot(normal, matrix_palette[m_indx + c_one].xyz);
    tmp.z = dot(normal, matrix_palette[m_indx + c_two].xyz);
    skinned += m_wt * tmp;
}

void main()
{
    vec4 skinned_position = vec4(float(c_zero));
    vec3 skinned_normal = vec3(float(c_zero));

    // Each index selects a bone; the palette stores three rows per bone.
    // The indices are attribute data, so the palette is indexed dynamically:
    // legal for uniforms (GLSL ES 1.00 Appendix A).
    int m_indx = int(a_matrix_indices.x) * c_three;
    skin_position(a_position, a_matrix_weights.x, m_indx, skinned_position);
    skin_normal(a_normal, a_matrix_weights.x, m_indx, skinned_normal);

    m_indx = int(a_matrix_indices.y) * c_three;
    skin_position(a_position, a_matrix_weights.y, m_indx, skinned_position);
    skin_normal(a_normal, a_matrix_weights.y, m_indx, skinned_normal);

    m_indx = int(a_matrix_indices.z) * c_three;
    skin_position(a_position, a_matrix_weights.z, m_indx, skinned_position);
    skin_normal(a_normal, a_matrix_weights.z, m_indx, skinned_normal);

    m_indx = int(a_matrix_indices.w) * c_three;
    skin_position(a_position, a_matrix_weights.w, m_indx, skinned_position);
    skin_normal(a_normal, a_matrix_weights.w, m_indx, skinned_normal);

    v_normal = normalize(skinned_normal);
    gl_Position = u_mvp_matrix * skinned_position;
}
