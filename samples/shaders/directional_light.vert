// Seed: "Directional Light" -- Blinn-Phong with a light at infinity (w = 0).
struct directional_light {
    vec3 direction;       // normalized light direction in eye space
    vec3 halfplane;       // normalized half-plane vector
    vec4 ambient_color;
    vec4 diffuse_color;
    vec4 specular_color;
};

struct material_properties {
    vec4 ambient_color;
    vec4 diffuse_color;
    vec4 specular_color;
    float specular_exponent;
};

const float c_zero = 0.0;
const float c_one = 1.0;

uniform material_properties material;
uniform directional_light light;

uniform mat4 u_mvp_matrix;
uniform mat3 u_normal_matrix;   // inverse transpose of the model-view matrix

attribute vec4 a_position;
attribute vec3 a_normal;

varying vec4 v_color;

// normal has been transformed into eye space and is a normalized value;
// returns the computed color.
vec4 directional_light_color(vec3 normal)
{
    vec4 computed_color = vec4(c_zero, c_zero, c_zero, c_zero);
    float ndotl;   // dot product of normal & light direction
    float ndoth;   // dot product of normal & half-plane vector

    ndotl = max(c_zero, dot(normal, light.direction));
    ndoth = max(c_zero, dot(normal, light.halfplane));

    computed_color += (light.ambient_color * material.ambient_color);
    computed_color += (ndotl * light.diffuse_color * material.diffuse_color);
    if (ndoth > c_zero)
    {
        computed_color += (pow(ndoth, material.specular_exponent) *
                           material.specular_color * light.specular_color);
    }
    return computed_color;
}

void main()
{
    vec3 normal = normalize(u_normal_matrix * a_normal);
    v_color = directional_light_color(normal);
    gl_Position = u_mvp_matrix * a_position;
}
