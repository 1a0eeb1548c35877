#version 330 core
// A point light: its rays spread from one position and weaken with distance d,
// attenuation = 1 / (k_c + k_l·d + k_q·d²) (constant, linear, quadratic).
// shaderdbg inspect attenuation --shader point_light

in vec3 v_normal;              // surface normal, not necessarily unit length
in vec3 v_position;            // the shaded point

uniform vec3 u_light_position;
uniform vec3 u_light_color;
uniform vec3 u_attenuation;    // k_c, k_l, k_q
uniform vec3 u_ambient;        // the scene's ambient light
uniform vec3 u_diffuse_color;  // material

out vec4 frag_color;

void main() {
    vec3 normal = normalize(v_normal);
    vec3 to_light = u_light_position - v_position;
    float light_distance = length(to_light);
    vec3 light_dir = to_light / light_distance;

    float falloff = u_attenuation.x + u_attenuation.y * light_distance
                  + u_attenuation.z * light_distance * light_distance;
    float attenuation = 1.0 / falloff;
    float n_dot_l = max(dot(normal, light_dir), 0.0);

    vec3 ambient = u_ambient * u_diffuse_color;
    vec3 diffuse = attenuation * n_dot_l * u_light_color * u_diffuse_color;
    vec3 color = ambient + diffuse;
    frag_color = vec4(color, 1.0);
}
