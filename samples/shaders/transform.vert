// Seed: "Transformation" -- the model-view-projection transform.
// uniforms used by the vertex shader
uniform mat4 u_mvp_matrix;   // matrix to convert P from model space to clip space.

// attributes input to the vertex shader
attribute vec4 a_position;   // input position value
attribute vec4 a_color;      // input vertex color

// varying variables - input to the fragment shader
varying vec4 v_color;        // output vertex color

void main()
{
    v_color = a_color;
    gl_Position = u_mvp_matrix * a_position;
}
