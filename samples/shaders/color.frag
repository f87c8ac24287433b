// A fragment shader to pair with the seed's vertex shaders: it modulates the
// interpolated vertex color with an optional texture.
precision mediump float;

uniform sampler2D s_texture;
uniform bool u_enable_texture;

varying vec4 v_color;
varying vec4 v_texcoord[2];

void main()
{
    vec4 color = v_color;
    if (u_enable_texture)
        color *= texture2D(s_texture, v_texcoord[0].xy);
    gl_FragColor = color;
}
