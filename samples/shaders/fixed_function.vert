// Seed: "GLES1.1 Fixed Pipeline" written as one vertex shader:
//  - transform normal and position to eye space (for lighting)
//  - rescale or normalization of the normal
//  - lighting computation for up to 8 lights (directional, point, spot)
//  - texture coordinate transformation for up to 2 units
//  - fog factor computation (linear, exp, exp2)
//  - per-vertex user clip plane factor
//  - point size with distance attenuation
//  - transform position to clip space
// Every feature is switched by a uniform, as a GLES 1.1 driver's state would be.

#define NUM_LIGHTS 8
#define NUM_TEXTURES 2

const float c_zero = 0.0;
const float c_one = 1.0;

const int FOG_LINEAR = 0;
const int FOG_EXP = 1;
const int FOG_EXP2 = 2;

struct light_source {
    vec4  position;              // eye space; w = 0 is a directional light
    vec4  ambient_color;
    vec4  diffuse_color;
    vec4  specular_color;
    vec3  spot_direction;        // normalized, eye space
    vec3  attenuation_factors;   // K0, K1, K2
    float spot_exponent;
    float spot_cutoff_angle;     // degrees; 180 disables the spot cone
};

struct material_properties {
    vec4  ambient_color;
    vec4  diffuse_color;
    vec4  specular_color;
    vec4  emissive_color;
    float specular_exponent;
};

uniform mat4 u_mvp_matrix;
uniform mat4 u_modelview_matrix;
uniform mat3 u_inv_modelview_matrix;   // inverse transpose, for normals

uniform bool  u_enable_lighting;
uniform bool  u_enable_color_material;  // a_color replaces ambient and diffuse
uniform bool  u_enable_rescale_normal;
uniform bool  u_enable_normalize;
uniform float u_rescale_factor;
uniform vec4  u_light_model_ambient;
uniform bool  u_light_enable[NUM_LIGHTS];
uniform light_source u_lights[NUM_LIGHTS];
uniform material_properties u_material;

uniform bool u_enable_tex[NUM_TEXTURES];
uniform bool u_enable_tex_matrix[NUM_TEXTURES];
uniform mat4 u_tex_matrix[NUM_TEXTURES];

uniform bool  u_enable_fog;
uniform int   u_fog_mode;
uniform float u_fog_density;
uniform float u_fog_start;
uniform float u_fog_end;

uniform bool u_enable_ucp;
uniform vec4 u_ucp_eqn;                 // user clip plane in eye space

uniform float u_point_size;
uniform vec3  u_point_attenuation;      // constant, linear, quadratic
uniform vec2  u_point_size_range;       // min, max

attribute vec4 a_position;
attribute vec4 a_color;
attribute vec3 a_normal;
attribute vec4 a_texcoord0;
attribute vec4 a_texcoord1;

varying vec4  v_front_color;
varying vec4  v_texcoord[NUM_TEXTURES];
varying float v_fog_factor;
varying float v_ucp_factor;

vec4 lighting_equation(int i, vec3 normal, vec4 eye_position, vec4 mat_ambient, vec4 mat_diffuse)
{
    vec4  computed_color = vec4(c_zero);
    vec3  lightdir;
    float att_factor = c_one;

    if (u_lights[i].position.w != c_zero)
    {
        // point or spot light: direction from the vertex, distance attenuation
        lightdir = u_lights[i].position.xyz - eye_position.xyz;
        vec3 att_dist;
        att_dist.x = c_one;
        att_dist.z = dot(lightdir, lightdir);
        att_dist.y = sqrt(att_dist.z);
        att_factor = c_one / dot(att_dist, u_lights[i].attenuation_factors);
        lightdir = normalize(lightdir);

        if (u_lights[i].spot_cutoff_angle < 180.0)
        {
            float spot_factor = dot(-lightdir, u_lights[i].spot_direction);
            if (spot_factor >= cos(radians(u_lights[i].spot_cutoff_angle)))
                spot_factor = pow(spot_factor, u_lights[i].spot_exponent);
            else
                spot_factor = c_zero;
            att_factor *= spot_factor;
        }
    }
    else
    {
        lightdir = normalize(u_lights[i].position.xyz);
    }

    if (att_factor > c_zero)
    {
        computed_color += u_lights[i].ambient_color * mat_ambient;
        float ndotl = max(c_zero, dot(normal, lightdir));
        computed_color += ndotl * u_lights[i].diffuse_color * mat_diffuse;
        if (ndotl > c_zero)
        {
            vec3 halfplane = normalize(lightdir + vec3(c_zero, c_zero, c_one));
            float ndoth = dot(normal, halfplane);
            if (ndoth > c_zero)
            {
                computed_color += pow(ndoth, u_material.specular_exponent) *
                                  u_material.specular_color * u_lights[i].specular_color;
            }
        }
        computed_color *= att_factor;
    }
    return computed_color;
}

float fog_factor(float distance)
{
    float f;
    if (u_fog_mode == FOG_LINEAR)
        f = (u_fog_end - distance) / (u_fog_end - u_fog_start);
    else if (u_fog_mode == FOG_EXP)
        f = exp(-(distance * u_fog_density));
    else
    {
        float d = distance * u_fog_density;
        f = exp(-(d * d));
    }
    return clamp(f, c_zero, c_one);
}

void main()
{
    vec4 eye_position = u_modelview_matrix * a_position;
    vec3 normal = u_inv_modelview_matrix * a_normal;
    if (u_enable_rescale_normal)
        normal = normal * u_rescale_factor;
    if (u_enable_normalize)
        normal = normalize(normal);

    vec4 mat_ambient = u_material.ambient_color;
    vec4 mat_diffuse = u_material.diffuse_color;
    if (u_enable_color_material)
    {
        mat_ambient = a_color;
        mat_diffuse = a_color;
    }

    if (u_enable_lighting)
    {
        vec4 color = u_material.emissive_color + u_light_model_ambient * mat_ambient;
        for (int i = 0; i < NUM_LIGHTS; i++)
        {
            if (u_light_enable[i])
                color += lighting_equation(i, normal, eye_position, mat_ambient, mat_diffuse);
        }
        color.a = mat_diffuse.a;
        v_front_color = clamp(color, c_zero, c_one);
    }
    else
    {
        v_front_color = a_color;
    }

    v_texcoord[0] = vec4(c_zero, c_zero, c_zero, c_one);
    if (u_enable_tex[0])
    {
        if (u_enable_tex_matrix[0])
            v_texcoord[0] = u_tex_matrix[0] * a_texcoord0;
        else
            v_texcoord[0] = a_texcoord0;
    }
    v_texcoord[1] = vec4(c_zero, c_zero, c_zero, c_one);
    if (u_enable_tex[1])
    {
        if (u_enable_tex_matrix[1])
            v_texcoord[1] = u_tex_matrix[1] * a_texcoord1;
        else
            v_texcoord[1] = a_texcoord1;
    }

    float eye_distance = length(eye_position.xyz);
    v_fog_factor = u_enable_fog ? fog_factor(eye_distance) : c_one;
    v_ucp_factor = u_enable_ucp ? dot(eye_position, u_ucp_eqn) : c_one;

    float att = dot(vec3(c_one, eye_distance, eye_distance * eye_distance), u_point_attenuation);
    gl_PointSize = clamp(u_point_size * inversesqrt(att), u_point_size_range.x, u_point_size_range.y);

    gl_Position = u_mvp_matrix * a_position;
}
